// Internal: the GL loader interposition of gl_interpose.cc, as seen by offscreen_context.cc.
#pragma once

#include <string>

namespace roadcalib::plots::internal {

// Whether the process resolves glXGetProcAddressARB and glewInit to the interposed versions of
// gl_interpose.cc (i.e. the executable exports them), judged through dlsym(RTLD_DEFAULT, ...).
bool LoaderInterposed();
bool GlewInitInterposed();

// Number of names answered through OSMesaGetProcAddress so far.
long LoaderNamesAnswered();

// What is wrong with the GL set-up, from the facts gathered at start-up; empty when nothing is.
// gl_version is glGetString(GL_VERSION) as text, or nullptr when it returned NULL.
std::string DiagnoseGlSetup(bool loader_interposed, bool glew_init_interposed,
                            const char* gl_version);

}  // namespace roadcalib::plots::internal
