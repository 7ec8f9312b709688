#include "report/transform_table.h"

#include <cmath>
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

std::string CameraPoseInWords(const Eigen::Isometry3d& T_vehicle_cam) {
  const Eigen::Vector3d p = T_vehicle_cam.translation();
  const Eigen::Matrix3d R = T_vehicle_cam.rotation();
  const Eigen::Vector3d axis = R.col(2);   // the optical axis in the vehicle frame
  const Eigen::Vector3d right = R.col(0);  // the image's rows, left to right
  const double left_deg = std::atan2(axis.y(), axis.x()) * kRadToDeg;
  const double up_deg = std::atan2(axis.z(), std::hypot(axis.x(), axis.y())) * kRadToDeg;
  // A level camera looking along `axis` has its rows along axis x up (pointing right); the roll
  // is the turn from there to `right` about the axis, clockwise seen from behind positive.
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d level_right = axis.cross(up);
  double roll_deg = 0.0;
  if (level_right.norm() > 1e-9) {
    const Eigen::Vector3d r0 = level_right.normalized();
    roll_deg = std::atan2(r0.cross(right).dot(axis), r0.dot(right)) * kRadToDeg;
  }
  const auto signed_words = [](double value, const char* positive, const char* negative, int decimals) {
    char text[96];
    std::snprintf(text, sizeof(text), "%.*f&deg; %s", decimals, std::abs(value),
                  value >= 0 ? positive : negative);
    return std::string(text);
  };
  char position[160];
  std::snprintf(position, sizeof(position),
                "%.3f m %s of the vehicle's origin, %.3f m to its %s and %.3f m %s it",
                std::abs(p.x()), p.x() >= 0 ? "ahead" : "behind", std::abs(p.y()),
                p.y() >= 0 ? "left" : "right", std::abs(p.z()), p.z() >= 0 ? "above" : "below");
  return std::string("The camera sits ") + position + "; it looks " +
         signed_words(up_deg, "up", "down", 2) + " from level and " +
         signed_words(left_deg, "left", "right", 2) + " of straight ahead, its image rolled " +
         signed_words(roll_deg, "clockwise", "anticlockwise", 2) + " (seen from behind it).";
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
