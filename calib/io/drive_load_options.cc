#include "calib/io/drive_load_options.h"

#include <stdexcept>

namespace roadcalib {

OxtsPositions ParseOxtsPositions(const std::string& text) {
  for (OxtsPositions positions :
       {OxtsPositions::kGps, OxtsPositions::kVelocity, OxtsPositions::kVelocityHorizontal}) {
    if (text == OxtsPositionsName(positions)) return positions;
  }
  throw std::invalid_argument("OXTS positions '" + text +
                              "' is not one of gps, velocity, velocity-horizontal");
}

const char* OxtsPositionsName(OxtsPositions positions) {
  switch (positions) {
    case OxtsPositions::kVelocity: return "velocity";
    case OxtsPositions::kVelocityHorizontal: return "velocity-horizontal";
    case OxtsPositions::kGps: break;
  }
  return "gps";
}

}  // namespace roadcalib
