#include "report/single_file.h"

#include <openssl/evp.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <vector>

#include "calib/io/input_error.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;

std::string MimeType(const fs::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".jpg" || extension == ".jpeg") return "image/jpeg";
  if (extension == ".svg") return "image/svg+xml";
  return "image/png";
}

std::string DataUri(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot be read to inline it into the single-file report");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file, "failed while it was read to inline it");
  std::string encoded(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int length = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(encoded.data()), bytes.data(),
                                     static_cast<int>(bytes.size()));
  encoded.resize(static_cast<std::size_t>(length));
  return "data:" + MimeType(file) + ";base64," + encoded;
}

}  // namespace

std::string InlinePictures(const std::string& html, const fs::path& dir, const std::string& folder) {
  const std::string src = "src=\"" + folder + "/";
  const std::string link = "<a href=\"" + folder + "/";
  std::string out;
  out.reserve(html.size());
  std::size_t at = 0;
  while (at < html.size()) {
    const std::size_t next_src = html.find(src, at);
    const std::size_t next_link = html.find(link, at);
    const std::size_t next = std::min(next_src, next_link);
    if (next == std::string::npos) {
      out.append(html, at, std::string::npos);
      break;
    }
    out.append(html, at, next - at);
    const bool is_link = next == next_link;
    const std::size_t name_begin = next + (is_link ? link.size() : src.size());
    const std::size_t name_end = html.find('"', name_begin);
    if (name_end == std::string::npos) {
      out.append(html, next, std::string::npos);
      break;
    }
    const std::string name = folder + "/" + html.substr(name_begin, name_end - name_begin);
    if (is_link) {
      out += "<a";  // the link's target is the picture inside it, now inlined
    } else {
      out += "src=\"" + DataUri(dir / name) + "\"";
    }
    at = name_end + 1;
  }
  return out;
}

}  // namespace roadcalib
