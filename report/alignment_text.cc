#include "report/alignment_text.h"

#include "report/html.h"

namespace roadcalib {

std::string PaintDistanceText(const PaintDistance& distance) {
  if (distance.camera_paint_pixels == 0) return "no paint seen";
  if (distance.lidar_paint_pixels == 0) return "no paint in the map's render";
  return (distance.clipped ? "at least " : "") + Fixed(distance.median_px, 1) + " px";
}

}  // namespace roadcalib
