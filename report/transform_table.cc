#include "report/transform_table.h"

#include <cstdio>

#include "render/common/angles.h"
#include "report/html.h"

namespace roadcalib {
namespace {

std::string Number(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%+.*f", decimals, value);
  return text;
}

}  // namespace

std::string AxesText(const Vector6d& v, int translation_decimals, int rotation_decimals) {
  return "x " + Number(v[0], translation_decimals) + " y " + Number(v[1], translation_decimals) +
         " z " + Number(v[2], translation_decimals) + " m, roll " +
         Number(v[3] * kRadToDeg, rotation_decimals) + " pitch " +
         Number(v[4] * kRadToDeg, rotation_decimals) + " yaw " +
         Number(v[5] * kRadToDeg, rotation_decimals) + " deg";
}

std::string TransformHtml(const std::string& name, const Eigen::Isometry3d& T) {
  std::string html = "<div class=\"transform\"><h3>" + HtmlEscape(name) + "</h3>\n<table class=\"matrix\">";
  for (int r = 0; r < 4; ++r) {
    html += "<tr>";
    for (int c = 0; c < 4; ++c) html += "<td>" + Number(T.matrix()(r, c), 6) + "</td>";
    html += "</tr>";
  }
  const Vector6d v = ToXyzRpy(T);
  const Eigen::Quaterniond q(T.rotation());
  html += "</table>\n<p><b>xyz</b> [" + Number(v[0], 4) + ", " + Number(v[1], 4) + ", " +
          Number(v[2], 4) + "] m<br><b>rpy</b> [" + Number(v[3] * kRadToDeg, 4) + ", " +
          Number(v[4] * kRadToDeg, 4) + ", " + Number(v[5] * kRadToDeg, 4) +
          "] deg<br><b>quaternion xyzw</b> [" + Number(q.x(), 6) + ", " + Number(q.y(), 6) + ", " +
          Number(q.z(), 6) + ", " + Number(q.w(), 6) + "]</p></div>\n";
  return html;
}

}  // namespace roadcalib
