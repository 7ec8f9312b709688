// The road's intensity averaged over many sweeps: each point takes the mean intensity of the map
// points within a small radius of it. One sweep's return is noisy (speckle, the laser's own
// noise), and a render that draws each disc with its own point's intensity shows that noise as a
// dense texture of edges that the camera's smooth asphalt does not have; the accumulated map has
// tens of returns within a few centimetres of any road point, from many sweeps, whose mean is the
// surface's reflectivity. The radius stays under half a marking's width (10-15 cm), so a marking
// keeps its contrast and its edges move by less than the radius.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace roadcalib {

// Replaces each intensity with the mean over the points within radius_m (itself included).
void SmoothIntensities(double radius_m, const std::vector<Eigen::Vector3f>& points,
                       std::vector<float>* intensity);

}  // namespace roadcalib
