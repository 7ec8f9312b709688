// One self-contained page from a report: every picture inlined, for mailing or attaching to a
// ticket (`roadcalib report DIR --single-file`).
#pragma once

#include <filesystem>
#include <string>

namespace roadcalib {

inline const char* SingleFileReportName() { return "report_single_file.html"; }
// Its group in the output folder's marker: a report written again without it removes the earlier
// single-file page, which would show another report.
inline constexpr const char* kSingleFileReportGroup = "single-file-report";

// `html` (a page in folder `dir`) with each <img src="FOLDER/..."> whose file lies under `dir`
// as a data: URI (base64; JPEG, PNG or SVG by extension), and the links to those files (a
// picture's "full size") taken out, since the picture itself is then the full size. Throws
// InputError naming a picture that cannot be read.
std::string InlinePictures(const std::string& html, const std::filesystem::path& dir,
                           const std::string& folder);

}  // namespace roadcalib
