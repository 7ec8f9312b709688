#include "tests/report/browser.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace roadcalib::test {
namespace {

namespace fs = std::filesystem;

// Injected at the top of <head>; see browser.h. The report element's id is built by
// concatenation so that the script's own text never matches it in the dumped DOM.
constexpr const char* kInstrumentation = R"JS(<script>
(function () {
  var problems = [];
  function add(kind, text) { problems.push(kind + ' ' + encodeURIComponent(String(text))); }
  function show(a) {
    try {
      if (a instanceof Error) return a.stack || String(a);
      return typeof a === 'object' ? JSON.stringify(a) : String(a);
    } catch (e) { return String(a); }
  }
  var original = console.error;
  console.error = function () {
    add('CONSOLE_ERROR', Array.prototype.map.call(arguments, show).join(' '));
    return original.apply(console, arguments);
  };
  window.addEventListener('error', function (e) {
    var t = e.target;
    if (t && t !== window && t.tagName) {
      if (t.tagName !== 'IMG') add('CONSOLE_ERROR', 'failed to load <' + t.tagName.toLowerCase() +
                                   '> ' + (t.src || t.href || ''));
      return;
    }
    add('CONSOLE_ERROR', 'Uncaught ' + e.message + ' (' + e.filename + ':' + e.lineno + ')');
  }, true);
  window.addEventListener('unhandledrejection', function (e) {
    add('CONSOLE_ERROR', 'Unhandled rejection: ' + show(e.reason));
  });
  document.addEventListener('DOMContentLoaded', function () {
    Array.prototype.forEach.call(document.images, function (i) { i.loading = 'eager'; });
  });
  // After the load event: settle every image (load or error; decoding at most 2 s), let late
  // timers run for kSettleMs of virtual time, then report.
  function within(promise, ms) {
    return Promise.race([promise, new Promise(function (r) { setTimeout(r, ms); })]);
  }
  window.addEventListener('load', function () {
    var images = Array.prototype.slice.call(document.images);
    Promise.all(images.map(function (img) {
      var settled = img.complete ? Promise.resolve() : new Promise(function (resolve) {
        img.addEventListener('load', resolve); img.addEventListener('error', resolve);
      });
      return within(settled.then(function () {
        return img.decode().catch(function () {});
      }), 2000);
    })).then(function () {
      setTimeout(function () {
        images.forEach(function (img) {
          if (!(img.complete && img.naturalWidth > 0))
            add('BROKEN_IMAGE', img.getAttribute('src') || img.currentSrc || '(no src)');
        });
        // Layout: the page no wider than the window; in each .grid2 every pair of children
        // (first and second, third and fourth, ...) side by side on one row.
        var root = document.documentElement;
        if (root.scrollWidth > root.clientWidth + 1)
          add('LAYOUT', 'the page is ' + root.scrollWidth + ' px wide in a ' + root.clientWidth + ' px window');
        Array.prototype.forEach.call(document.querySelectorAll('.grid2'), function (grid, g) {
          var items = grid.children;
          for (var k = 0; k + 1 < items.length; k += 2) {
            var a = items[k].getBoundingClientRect(), b = items[k + 1].getBoundingClientRect();
            if (Math.abs(a.top - b.top) > 1 || b.left <= a.left)
              add('LAYOUT', 'grid ' + g + (grid.id ? ' (' + grid.id + ')' : '') + ': items ' + k + ' and ' +
                  (k + 1) + ' are not side by side');
          }
        });
        var out = document.createElement('script');
        out.type = 'text/plain';
        out.id = 'roadcalib-browser' + '-report';
        out.textContent = problems.concat(['DONE']).join('\n');
        document.head.appendChild(out);
      }, SETTLE_MS);
    });
  });
})();
</script>
)JS";
constexpr const char* kReportMarker = "id=\"roadcalib-browser-report\"";

std::string ReadFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A file:// URL for an absolute path, percent-encoding all but unreserved characters and '/'.
std::string FileUrl(const fs::path& absolute) {
  std::string url = "file://";
  for (unsigned char c : absolute.string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      url += static_cast<char>(c);
    } else {
      static const char* kHex = "0123456789ABCDEF";
      url += '%';
      url += kHex[c >> 4];
      url += kHex[c & 15];
    }
  }
  return url;
}

std::string PercentDecode(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() &&
        std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

// Inserts <base> and the script right after the <head> start tag (or, with no <head>, after the
// doctype, where the parser puts them into an implied head).
std::string Instrument(const std::string& html, const fs::path& page_folder, int settle_ms) {
  std::string script = kInstrumentation;
  script.replace(script.find("SETTLE_MS"), 9, std::to_string(settle_ms));
  const std::string injected = "<base href=\"" + FileUrl(page_folder) + "/\">\n" + script;
  const std::string lower = Lower(html);
  size_t at = std::string::npos;
  for (size_t pos = lower.find("<head"); pos != std::string::npos;
       pos = lower.find("<head", pos + 5)) {
    const char next = pos + 5 < lower.size() ? lower[pos + 5] : '>';
    if (next == '>' || std::isspace(static_cast<unsigned char>(next))) {
      at = lower.find('>', pos);
      if (at != std::string::npos) ++at;
      break;
    }
  }
  if (at == std::string::npos) {
    const size_t doctype = lower.find("<!doctype");
    at = doctype == std::string::npos ? 0 : lower.find('>', doctype) + 1;
  }
  return html.substr(0, at) + injected + html.substr(at);
}

// Runs argv with stdout and stderr into files; kills its process group after timeout_s.
// Returns the exit status, or -1 when it was killed for the timeout.
int Run(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err,
        double timeout_s) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed for " + argv[0]);
  if (pid == 0) {
    setpgid(0, 0);
    const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (out_fd < 0 || err_fd < 0 || null_fd < 0) _exit(126);
    dup2(null_fd, 0);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    execv(args[0], args.data());
    _exit(127);
  }
  setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Helpers chromium may have left in its process group.
  kill(-pid, SIGKILL);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::string BrowserResult::Summary() const {
  std::ostringstream s;
  s << (finished ? "page loaded" : "page did NOT finish loading or chromium failed")
    << " (chromium exit status " << exit_status << ", " << wall_s << " s, report "
    << (dom.find(kReportMarker) == std::string::npos ? "absent" : "present") << " in the DOM); "
    << console_errors.size() << " console error(s), " << broken_images.size()
    << " broken image(s), " << layout_problems.size() << " layout problem(s).";
  for (const auto& e : console_errors) s << "\n  console error: " << e;
  for (const auto& i : broken_images) s << "\n  broken image: " << i;
  for (const auto& l : layout_problems) s << "\n  layout: " << l;
  if (!finished)
    s << "\n  chromium stderr (tail): "
      << chromium_stderr.substr(chromium_stderr.size() > 2000 ? chromium_stderr.size() - 2000 : 0);
  return s.str();
}

bool ChromiumAvailable(const BrowserOptions& options) {
  return access(options.chromium.c_str(), X_OK) == 0;
}

BrowserResult LoadPage(const fs::path& page, const BrowserOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (!ChromiumAvailable(options)) {
    throw std::runtime_error(
        options.chromium.string() +
        " is missing: apt-get install chromium (scripts/install_dependencies.sh)");
  }
  const fs::path absolute = fs::absolute(page);
  const std::string html = ReadFile(absolute);

  std::string folder_template = (fs::temp_directory_path() / "roadcalib-browser-XXXXXX").string();
  if (mkdtemp(folder_template.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  const fs::path work = folder_template;
  const fs::path copy = work / "page.html";
  {
    std::ofstream out(copy, std::ios::binary);
    out << Instrument(html, absolute.parent_path(), options.settle_ms);
  }

  std::vector<std::string> argv = {
      options.chromium.string(),
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--user-data-dir=" + (work / "profile").string(),
      "--enable-logging=stderr",
      "--v=0",
      "--hide-scrollbars",
      "--virtual-time-budget=" + std::to_string(options.virtual_time_budget_ms),
      "--window-size=" + std::to_string(options.window_width_px) + "," +
          std::to_string(options.window_height_px),
      "--dump-dom"};
  if (!options.screenshot.empty()) {
    argv.push_back("--screenshot=" + fs::absolute(options.screenshot).string());
  }
  argv.push_back(FileUrl(copy));

  BrowserResult result;
  const int status = Run(argv, work / "stdout.txt", work / "stderr.txt", options.timeout_s);
  result.exit_status = status;
  result.dom = ReadFile(work / "stdout.txt");
  result.chromium_stderr = ReadFile(work / "stderr.txt");
  std::error_code ignored;
  fs::remove_all(work, ignored);

  std::istringstream err_lines(result.chromium_stderr);
  for (std::string line; std::getline(err_lines, line);) {
    const size_t console = line.find(":CONSOLE");
    const size_t text = line.find("] ", console);
    if (console != std::string::npos && text != std::string::npos) {
      result.console_log.push_back(line.substr(text + 2));
    }
  }

  const size_t marker = result.dom.find(kReportMarker);
  if (status == 0 && marker != std::string::npos) {
    const size_t begin = result.dom.find('>', marker) + 1;
    const size_t end = result.dom.find("</script>", begin);
    std::istringstream lines(result.dom.substr(begin, end - begin));
    for (std::string line; std::getline(lines, line);) {
      if (line == "DONE") result.finished = true;
      const size_t space = line.find(' ');
      if (space == std::string::npos) continue;
      const std::string kind = line.substr(0, space);
      const std::string value = PercentDecode(line.substr(space + 1));
      if (kind == "CONSOLE_ERROR") result.console_errors.push_back(value);
      if (kind == "BROKEN_IMAGE") result.broken_images.push_back(value);
      if (kind == "LAYOUT") result.layout_problems.push_back(value);
    }
  }
  if (!options.screenshot.empty() && !fs::is_regular_file(options.screenshot)) {
    result.finished = false;
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace roadcalib::test
