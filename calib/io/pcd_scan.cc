#include "calib/io/pcd_scan.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "calib/io/input_error.h"

namespace roadcalib {
namespace {

// Reads a float32 field of point `index`; the field must have been checked to be FLOAT32.
float FieldValue(const pcl::PCLPointCloud2& cloud, const pcl::PCLPointField& field,
                 std::size_t index) {
  float value = 0.0F;
  const std::size_t row = index / cloud.width;
  const std::size_t col = index % cloud.width;
  std::memcpy(&value, &cloud.data[row * cloud.row_step + col * cloud.point_step + field.offset],
              sizeof(float));
  return value;
}

const pcl::PCLPointField* FindFloatField(const pcl::PCLPointCloud2& cloud, const std::string& name,
                                         const std::filesystem::path& file) {
  for (const auto& field : cloud.fields) {
    if (field.name != name) continue;
    if (field.datatype != pcl::PCLPointField::FLOAT32 || field.count != 1) {
      throw InputError(file, "field '" + name + "' must be a single float32");
    }
    return &field;
  }
  return nullptr;
}

// PCL's reader trusts the header: it allocates WIDTH x HEIGHT points before it looks at the data,
// and fields of size 0, counts that overflow 32 bits or a compressed block claiming gigabytes
// overrun its buffers. The header is read here first and refused when it cannot fit the file.
void CheckPcdHeader(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t width = 0, height = 0, point_bytes = 0;
  std::vector<std::uint64_t> sizes, counts;
  std::string line, data;
  for (int lines = 0; lines < 64 && data.empty() && std::getline(in, line); ++lines) {
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    std::uint64_t value = 0;
    if (key == "WIDTH") fields >> width;
    if (key == "HEIGHT") fields >> height;
    if (key == "SIZE") while (fields >> value) sizes.push_back(value);
    if (key == "COUNT") while (fields >> value) counts.push_back(value);
    if (key == "DATA") fields >> data;
  }
  // As PCL reads it: by the word's beginning.
  if (data.rfind("binary_compressed", 0) == 0) {
    data = "binary_compressed";
  } else if (data.rfind("binary", 0) == 0) {
    data = "binary";
  }
  if (data.empty()) throw InputError(file, "not a PCD file (no DATA line in its header)");
  if (counts.empty()) counts.assign(sizes.size(), 1);
  if (sizes.empty() || counts.size() != sizes.size()) {
    throw InputError(file, "PCD's SIZE and COUNT do not name the same fields");
  }
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (!(sizes[i] == 1 || sizes[i] == 2 || sizes[i] == 4 || sizes[i] == 8) || counts[i] == 0 ||
        counts[i] > 4096) {
      throw InputError(file, "PCD field " + std::to_string(i + 1) + " has no valid SIZE and COUNT");
    }
    point_bytes += sizes[i] * counts[i];
  }
  const std::uint64_t header_bytes = static_cast<std::uint64_t>(in.tellg());
  const std::uint64_t file_bytes = std::filesystem::file_size(file);
  const std::uint64_t data_bytes = file_bytes > header_bytes ? file_bytes - header_bytes : 0;
  const std::uint64_t points = width * height;
  constexpr std::uint64_t kMaxBytes = std::uint64_t{1} << 31;  // PCL indexes the data with int
  if (width >= kMaxBytes || height >= kMaxBytes || points * point_bytes >= kMaxBytes) {
    throw InputError(file, "PCD's WIDTH x HEIGHT is more points than a scan holds");
  }
  if ((data == "ascii" && points > data_bytes) ||  // at least a character a point
      (data == "binary" && points * point_bytes > data_bytes)) {
    throw InputError(file, "PCD is truncated: its header announces " + std::to_string(points) +
                               " points of " + std::to_string(point_bytes) + " bytes");
  }
  if (data == "binary_compressed") {  // two uint32 sizes, then the compressed block
    std::uint32_t block[2] = {0, 0};
    if (!in.read(reinterpret_cast<char*>(block), sizeof(block)) || block[0] + 8ULL > data_bytes ||
        block[1] != points * point_bytes) {
      throw InputError(file, "PCD's compressed data does not match its header");
    }
  }
}

}  // namespace

LidarScan ReadPcdScan(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file, "scan file is missing or unreadable");
  }
  CheckPcdHeader(file);
  pcl::PCLPointCloud2 cloud;
  pcl::PCDReader reader;
  // PCL's read() crashes on a file without a valid header, so the header is checked first.
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  int binary = 0;
  unsigned int data_offset = 0;
  if (reader.readHeader(file.string(), cloud, origin, orientation, version, binary, data_offset) !=
          0 ||
      cloud.fields.empty()) {
    throw InputError(file, "not a PCD file (no valid header with FIELDS)");
  }
  if (static_cast<std::size_t>(cloud.width) * cloud.height == 0) {
    throw InputError(file, "PCD holds no points");
  }
  if (reader.read(file.string(), cloud) != 0) {
    throw InputError(file, "not a readable PCD file (data malformed or truncated)");
  }
  // What PCL read must hold every point it says it has, each field inside its point.
  for (const auto& field : cloud.fields) {
    const std::uint64_t size = static_cast<std::uint64_t>(pcl::getFieldSize(field.datatype));
    if (field.offset + size * field.count > cloud.point_step) {
      throw InputError(file, "PCD field '" + field.name + "' lies outside its point");
    }
  }
  if (cloud.row_step < std::uint64_t{cloud.width} * cloud.point_step ||
      cloud.data.size() < std::uint64_t{cloud.height} * cloud.row_step) {
    throw InputError(file, "PCD's data holds fewer points than its header says");
  }
  const pcl::PCLPointField* fields[3] = {FindFloatField(cloud, "x", file),
                                         FindFloatField(cloud, "y", file),
                                         FindFloatField(cloud, "z", file)};
  const pcl::PCLPointField* intensity = FindFloatField(cloud, "intensity", file);
  const pcl::PCLPointField* time = FindFloatField(cloud, "t", file);
  if (!fields[0] || !fields[1] || !fields[2] || !intensity) {
    throw InputError(file, "PCD must have float32 fields x, y, z and intensity");
  }
  const std::size_t count = static_cast<std::size_t>(cloud.width) * cloud.height;
  LidarScan scan;
  scan.points_lidar.resize(count);
  scan.intensity.resize(count);
  if (time) scan.time_offset_s.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    scan.points_lidar[i] = Eigen::Vector3f(FieldValue(cloud, *fields[0], i),
                                           FieldValue(cloud, *fields[1], i),
                                           FieldValue(cloud, *fields[2], i));
    scan.intensity[i] = FieldValue(cloud, *intensity, i);
    if (time) scan.time_offset_s[i] = FieldValue(cloud, *time, i);
  }
  return scan;
}

void WritePcdScan(const LidarScan& scan, const std::filesystem::path& file) {
  pcl::PCLPointCloud2 cloud;
  const char* names[] = {"x", "y", "z", "intensity", "t"};
  const int field_count = scan.HasPointTime() ? 5 : 4;
  for (int f = 0; f < field_count; ++f) {
    pcl::PCLPointField field;
    field.name = names[f];
    field.offset = static_cast<pcl::uindex_t>(f * sizeof(float));
    field.datatype = pcl::PCLPointField::FLOAT32;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.width = static_cast<pcl::uindex_t>(scan.size());
  cloud.height = 1;
  cloud.point_step = static_cast<pcl::uindex_t>(field_count * sizeof(float));
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = true;
  cloud.data.resize(cloud.row_step);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    float values[5] = {scan.points_lidar[i].x(), scan.points_lidar[i].y(),
                       scan.points_lidar[i].z(), scan.intensity[i],
                       scan.HasPointTime() ? scan.time_offset_s[i] : 0.0F};
    std::memcpy(&cloud.data[i * cloud.point_step], values, cloud.point_step);
  }
  pcl::PCDWriter writer;
  if (writer.writeBinary(file.string(), cloud) != 0) {
    throw InputError(file, "could not write the PCD scan");
  }
}

}  // namespace roadcalib
