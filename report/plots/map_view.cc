#include "report/plots/map_view.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "report/plots/context_binding.h"
#include "report/plots/offscreen_context.h"
#include "report/plots/palette.h"
#include "report/plots/vtk_support.h"

namespace roadcalib::plots {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kViewAngleDeg = 30.0;  // VTK's vertical field of view

// The view's geometry relative to `origin` (subtracted before converting to float, so that
// UTM-sized coordinates keep centimetre precision).
struct Geometry {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3f> points;  // subsampled
  std::vector<double> values;           // one per kept point, or empty
  std::vector<Eigen::Vector3d> trajectory;
  std::vector<std::vector<Eigen::Vector3d>> frusta;  // apex, then the 4 far corners
};

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<size_t>(std::clamp(q, 0.0, 1.0) * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

std::vector<Eigen::Vector3d> FrustumCorners(const Frustum& f) {
  const Eigen::Matrix3d R = f.T_world_cam.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = f.T_world_cam.topRightCorner<3, 1>();
  std::vector<Eigen::Vector3d> corners{t};
  const double us[4] = {0.0, static_cast<double>(f.width_px), static_cast<double>(f.width_px), 0.0};
  const double vs[4] = {0.0, 0.0, static_cast<double>(f.height_px),
                        static_cast<double>(f.height_px)};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p_cam((us[i] - f.cx) / f.fx * f.depth_m,
                                (vs[i] - f.cy) / f.fy * f.depth_m, f.depth_m);
    corners.push_back(R * p_cam + t);
  }
  return corners;
}

Geometry Collect(const MapView& view) {
  Geometry g;
  // Origin: the mean of the trajectory, else of the first point, else of the first frustum.
  if (view.trajectory_world.cols() > 0) {
    g.origin = view.trajectory_world.rowwise().mean();
  } else if (view.points_world.cols() > 0) {
    g.origin = view.points_world.col(0);
  } else if (!view.frusta.empty()) {
    g.origin = view.frusta[0].T_world_cam.topRightCorner<3, 1>();
  }
  const auto n = static_cast<size_t>(view.points_world.cols());
  const size_t stride = std::max<size_t>(1, (n + view.max_points - 1) / view.max_points);
  g.points.reserve(n / stride + 1);
  if (!view.point_values.empty()) g.values.reserve(n / stride + 1);
  for (size_t i = 0; i < n; i += stride) {
    g.points.push_back(
        (view.points_world.col(static_cast<Eigen::Index>(i)) - g.origin).cast<float>());
    if (!view.point_values.empty()) g.values.push_back(view.point_values[i]);
  }
  for (Eigen::Index i = 0; i < view.trajectory_world.cols(); ++i) {
    g.trajectory.push_back(view.trajectory_world.col(i) - g.origin);
  }
  for (const Frustum& f : view.frusta) {
    auto corners = FrustumCorners(f);
    for (auto& c : corners) c -= g.origin;
    g.frusta.push_back(std::move(corners));
  }
  return g;
}

vtkSmartPointer<vtkActor> PointsActor(const MapView& view, const Geometry& g) {
  const auto n = static_cast<vtkIdType>(g.points.size());
  auto coordinates = vtkSmartPointer<vtkFloatArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  std::copy_n(g.points.front().data(), 3 * n, coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);

  // One vertex cell per point, built directly as offsets and connectivity.
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(n + 1);
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  vertices->SetData(offsets, connectivity);

  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  unsigned char* rgb = colors->GetPointer(0);
  if (g.values.empty()) {
    std::fill(rgb, rgb + 3 * n, static_cast<unsigned char>(190));
  } else {
    const double lo = view.value_min.value_or(Percentile(g.values, 0.02));
    double hi = view.value_max.value_or(Percentile(g.values, 0.98));
    if (!(hi > lo)) hi = lo + 1.0;
    for (vtkIdType i = 0; i < n; ++i) {
      const auto c = internal::Viridis((g.values[i] - lo) / (hi - lo));
      std::copy(c.begin(), c.end(), rgb + 3 * i);
    }
  }

  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  poly->GetPointData()->SetScalars(colors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(static_cast<float>(view.point_size_px));
  actor->GetProperty()->LightingOff();
  return actor;
}

// Line segments (pairs of points) or one polyline, each cell with its own colour.
vtkSmartPointer<vtkActor> LinesActor(const std::vector<std::vector<Eigen::Vector3d>>& polylines,
                                     const std::vector<Eigen::Vector3d>& colors, double width_px) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto cell_colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  cell_colors->SetNumberOfComponents(3);
  for (size_t k = 0; k < polylines.size(); ++k) {
    lines->InsertNextCell(static_cast<int>(polylines[k].size()));
    for (const auto& p : polylines[k]) lines->InsertCellPoint(points->InsertNextPoint(p.data()));
    const Eigen::Vector3d c = 255.0 * colors[k];
    cell_colors->InsertNextTuple3(std::round(c.x()), std::round(c.y()), std::round(c.z()));
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetCellData()->SetScalars(cell_colors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width_px));
  actor->GetProperty()->LightingOff();
  return actor;
}

// Places the camera on the focal point's side given by azimuth and elevation, at the distance
// where every corner of the data's (robust, oriented) box lies inside the field of view.
void FrameCamera(const MapView& view, const Geometry& g, vtkCamera* camera) {
  const Eigen::Vector3d up = view.up_world.normalized();
  // The horizontal basis: e1 along the data's longest horizontal extent.
  Eigen::Vector3d e1 = up.unitOrthogonal();
  std::vector<Eigen::Vector3d> samples(g.trajectory.begin(), g.trajectory.end());
  const size_t step = std::max<size_t>(1, g.points.size() / 20000);
  for (size_t i = 0; i < g.points.size(); i += step) samples.push_back(g.points[i].cast<double>());
  for (const auto& f : g.frusta) samples.insert(samples.end(), f.begin(), f.end());
  if (samples.size() >= 2) {
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - up * up.transpose();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& s : samples) mean += P * s;
    mean /= static_cast<double>(samples.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto& s : samples) {
      const Eigen::Vector3d d = P * s - mean;
      covariance += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d major = P * solver.eigenvectors().col(2);
    if (major.norm() > 1e-9) e1 = major.normalized();
  }
  const Eigen::Vector3d e2 = up.cross(e1);

  // Robust extents of the box in (e1, e2, up), from the 1st to the 99th percentile of the points
  // and the full extent of the trajectory and the frusta.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  const Eigen::Matrix3d B =
      (Eigen::Matrix3d() << e1.transpose(), e2.transpose(), up.transpose()).finished();
  if (!g.points.empty()) {
    std::vector<double> coordinate[3];
    for (size_t i = 0; i < g.points.size(); i += step) {
      const Eigen::Vector3d q = B * g.points[i].cast<double>();
      for (int a = 0; a < 3; ++a) coordinate[a].push_back(q[a]);
    }
    for (int a = 0; a < 3; ++a) {
      lo[a] = Percentile(coordinate[a], 0.01);
      hi[a] = Percentile(coordinate[a], 0.99);
    }
  }
  auto extend = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = B * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  for (const auto& p : g.trajectory) extend(p);
  for (const auto& f : g.frusta)
    for (const auto& p : f) extend(p);
  const Eigen::Vector3d center_box = 0.5 * (lo + hi);
  const Eigen::Vector3d focal = B.transpose() * center_box;

  // The direction from the focal point to the camera.
  double azimuth = kPi / 2.0;  // default: from the e2 side, so e1 runs across the image
  Eigen::Vector3d h1 = e1;
  if (view.azimuth_deg) {
    azimuth = *view.azimuth_deg * kPi / 180.0;
    const Eigen::Vector3d x_h =
        (Eigen::Vector3d::UnitX() - up * up.x()).norm() > 1e-6
            ? Eigen::Vector3d(Eigen::Vector3d::UnitX() - up * up.x()).normalized()
            : up.unitOrthogonal();
    h1 = x_h;
  }
  const Eigen::Vector3d h2 = up.cross(h1);
  Eigen::Vector3d horizontal = std::cos(azimuth) * h1 + std::sin(azimuth) * h2;
  // By default, the drive runs from left to right across the image (screen right = up x back).
  if (!view.azimuth_deg && g.trajectory.size() >= 2 &&
      (g.trajectory.back() - g.trajectory.front()).dot(up.cross(horizontal)) < 0.0) {
    horizontal = -horizontal;
  }
  const double elevation = std::clamp(view.elevation_deg, 1.0, 89.0) * kPi / 180.0;
  const Eigen::Vector3d back = std::cos(elevation) * horizontal + std::sin(elevation) * up;
  // Image axes: right and up on the screen.
  const Eigen::Vector3d right = up.cross(back).normalized();
  const Eigen::Vector3d screen_up = back.cross(right).normalized();

  const double tan_v = std::tan(0.5 * kViewAngleDeg * kPi / 180.0);
  const double tan_h = tan_v * view.width_px / view.height_px;
  double distance = 1.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d q((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                            (corner & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d p = B.transpose() * q - focal;
    const double toward_camera = p.dot(back);
    distance = std::max({distance, toward_camera + std::abs(p.dot(right)) / tan_h,
                         toward_camera + std::abs(p.dot(screen_up)) / tan_v});
  }
  distance *= 1.04;  // a small margin
  camera->SetViewAngle(kViewAngleDeg);
  camera->SetFocalPoint(focal.data());
  const Eigen::Vector3d position = focal + distance * back;
  camera->SetPosition(position.data());
  camera->SetViewUp(screen_up.data());
}

}  // namespace

std::string MapView::Problem() const {
  if (width_px < 64 || width_px > 8192 || height_px < 64 || height_px > 8192) {
    return "width_px x height_px is " + std::to_string(width_px) + "x" + std::to_string(height_px) +
           ", expected 64..8192 each";
  }
  if (!point_values.empty() && point_values.size() != static_cast<size_t>(points_world.cols())) {
    return "point_values has " + std::to_string(point_values.size()) + " values for " +
           std::to_string(points_world.cols()) + " points (expected one per point, or none)";
  }
  if (!points_world.allFinite()) return "points_world holds NaN or infinity";
  if (!trajectory_world.allFinite()) return "trajectory_world holds NaN or infinity";
  if (max_points < 1) return "max_points must be >= 1";
  if (jpeg_quality < 1 || jpeg_quality > 100) return "jpeg_quality must be from 1 to 100";
  if (!(point_size_px > 0.0)) return "point_size_px must be > 0";
  if (!(up_world.norm() > 0.0)) return "up_world must not be zero";
  if (points_world.cols() == 0 && trajectory_world.cols() == 0 && frusta.empty()) {
    return "nothing to draw: points_world, trajectory_world and frusta are all empty";
  }
  for (size_t i = 0; i < frusta.size(); ++i) {
    const Frustum& f = frusta[i];
    if (!(f.fx > 0.0 && f.fy > 0.0 && f.width_px > 0 && f.height_px > 0 && f.depth_m > 0.0) ||
        !f.T_world_cam.allFinite()) {
      return "frusta[" + std::to_string(i) +
             "]: expected fx, fy, width_px, height_px, depth_m > 0 and a finite T_world_cam";
    }
  }
  return {};
}

void WriteMapView(const MapView& view, const std::filesystem::path& png) {
  WriteMapView(view, png, OffscreenContext::Shared());
}

void WriteMapView(const MapView& view, const std::filesystem::path& png,
                  OffscreenContext& context) {
  const std::string what = "WriteMapView(" + png.string() + ")";
  const std::string problem = view.Problem();
  if (!problem.empty()) throw std::invalid_argument(what + ": " + problem);
  const Geometry g = Collect(view);

  internal::ContextBinding binding(context, view.width_px, view.height_px);
  internal::VtkMessageCapture messages;
  {
    auto window = internal::NewRenderWindow(view.width_px, view.height_px);
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetBackground(0.13, 0.14, 0.16);
    window->AddRenderer(renderer);
    if (!g.points.empty()) renderer->AddActor(PointsActor(view, g));
    if (g.trajectory.size() >= 2) {
      renderer->AddActor(LinesActor({g.trajectory}, {Eigen::Vector3d(1.0, 0.25, 0.2)}, 3.0));
    }
    if (!g.frusta.empty()) {
      std::vector<std::vector<Eigen::Vector3d>> edges;
      std::vector<Eigen::Vector3d> colors;
      for (size_t k = 0; k < g.frusta.size(); ++k) {
        const auto& c = g.frusta[k];
        const Eigen::Vector3d color =
            view.frusta[k].color_rgb.value_or(Eigen::Vector3d(1.0, 1.0, 1.0));
        for (int i = 1; i <= 4; ++i) {
          edges.push_back({c[0], c[i]});
          colors.push_back(color);
        }
        edges.push_back({c[1], c[2], c[3], c[4], c[1]});
        colors.push_back(color);
      }
      renderer->AddActor(LinesActor(edges, colors, 2.0));
    }
    if (!view.title.empty()) {
      auto text = vtkSmartPointer<vtkTextActor>::New();
      text->SetInput(view.title.c_str());
      text->GetTextProperty()->SetFontSize(std::max(14, view.height_px / 36));
      text->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
      text->SetDisplayPosition(12, view.height_px - 12 - std::max(14, view.height_px / 36));
      renderer->AddViewProp(text);
    }
    FrameCamera(view, g, renderer->GetActiveCamera());
    renderer->ResetCameraClippingRange();
    window->Render();
    internal::WriteImage(internal::ReadBack(window), png, view.jpeg_quality);
  }
  messages.ThrowIfErrors(what);
}

}  // namespace roadcalib::plots
