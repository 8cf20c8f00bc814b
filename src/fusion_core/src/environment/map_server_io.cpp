#include "fusion_core/environment/map_server_io.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace fusion_core::environment {

namespace {

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

struct Pgm {
  int width = 0;
  int height = 0;
  int maxval = 0;
  std::vector<int> pixels;  // row 0 = top of the image
};

// Next header token, skipping white space and '#' comments.
std::string token(const std::string& bytes, std::size_t& pos) {
  while (pos < bytes.size()) {
    const unsigned char c = static_cast<unsigned char>(bytes[pos]);
    if (c == '#') {
      while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
    } else if (std::isspace(c)) {
      ++pos;
    } else {
      break;
    }
  }
  const std::size_t start = pos;
  while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos])) &&
         bytes[pos] != '#') {
    ++pos;
  }
  return bytes.substr(start, pos - start);
}

int positiveInt(const std::string& text, const std::string& what, const std::string& file) {
  try {
    std::size_t used = 0;
    const long v = std::stol(text, &used);
    if (used == text.size() && v > 0 && v <= 1000000) return static_cast<int>(v);
  } catch (const std::exception&) {
  }
  throw MapIoError(file + ": bad PGM " + what + " '" + text + "'");
}

Pgm readPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapIoError(path + ": cannot open image");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  const std::string magic = token(bytes, pos);
  if (magic != "P5" && magic != "P2") {
    throw MapIoError(path + ": not a PGM (P5 or P2) image, magic '" + magic + "'");
  }
  Pgm pgm;
  pgm.width = positiveInt(token(bytes, pos), "width", path);
  pgm.height = positiveInt(token(bytes, pos), "height", path);
  pgm.maxval = positiveInt(token(bytes, pos), "maxval", path);
  if (pgm.maxval > 255) throw MapIoError(path + ": 16-bit PGM (maxval > 255) not supported");
  const std::size_t count = static_cast<std::size_t>(pgm.width) * pgm.height;
  pgm.pixels.resize(count);
  if (magic == "P5") {
    ++pos;  // the single white-space character after maxval
    if (bytes.size() < pos + count) throw MapIoError(path + ": truncated PGM data");
    for (std::size_t i = 0; i < count; ++i) {
      pgm.pixels[i] = static_cast<unsigned char>(bytes[pos + i]);
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      const std::string t = token(bytes, pos);
      if (t.empty()) throw MapIoError(path + ": truncated PGM data");
      int v = -1;
      try {
        v = std::stoi(t);
      } catch (const std::exception&) {
      }
      if (v < 0 || v > pgm.maxval) throw MapIoError(path + ": bad PGM pixel '" + t + "'");
      pgm.pixels[i] = v;
    }
  }
  return pgm;
}

template <typename T>
T required(const YAML::Node& root, const std::string& key, const std::string& file) {
  const YAML::Node node = root[key];
  if (!node) throw MapIoError(file + ": missing key '" + key + "'");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw MapIoError(file + ": key '" + key + "' has the wrong type");
  }
}

}  // namespace

OccupancyRaster readMapServerMap(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw MapIoError(yaml_path + ": " + e.what());
  }
  if (!root.IsMap()) throw MapIoError(yaml_path + ": not a YAML map");
  const std::string image = required<std::string>(root, "image", yaml_path);
  const double resolution = required<double>(root, "resolution", yaml_path);
  const std::vector<double> origin = required<std::vector<double>>(root, "origin", yaml_path);
  const double occupied_thresh = required<double>(root, "occupied_thresh", yaml_path);
  const double free_thresh = required<double>(root, "free_thresh", yaml_path);
  const int negate = root["negate"] ? required<int>(root, "negate", yaml_path) : 0;
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw MapIoError(yaml_path + ": resolution must be positive");
  }
  if (origin.size() != 3 || !std::isfinite(origin[0]) || !std::isfinite(origin[1])) {
    throw MapIoError(yaml_path + ": origin must be [x, y, yaw]");
  }
  if (std::fabs(origin[2]) > 1e-9) {
    throw MapIoError(yaml_path + ": rotated maps (origin yaw != 0) are not supported");
  }
  if (!(free_thresh >= 0.0 && free_thresh < occupied_thresh && occupied_thresh <= 1.0)) {
    throw MapIoError(yaml_path + ": need 0 <= free_thresh < occupied_thresh <= 1");
  }
  if (negate != 0 && negate != 1) throw MapIoError(yaml_path + ": negate must be 0 or 1");
  const std::string image_path =
      image.empty() || image[0] == '/' ? image : directoryOf(yaml_path) + image;
  const Pgm pgm = readPgm(image_path);

  OccupancyRaster raster;
  raster.resolution = resolution;
  raster.origin_x = origin[0];
  raster.origin_y = origin[1];
  raster.width = pgm.width;
  raster.height = pgm.height;
  raster.data.resize(pgm.pixels.size());
  for (int row = 0; row < pgm.height; ++row) {
    for (int column = 0; column < pgm.width; ++column) {
      // map_server: 8-bit value, negate, occ = (255 - value) / 255; image top = last map row.
      double value =
          pgm.pixels[static_cast<std::size_t>(row) * pgm.width + column] * 255.0 / pgm.maxval;
      if (negate) value = 255.0 - value;
      const double occ = (255.0 - value) / 255.0;
      std::int8_t out = OccupancyRaster::kUnknown;
      if (occ > occupied_thresh) {
        out = 100;
      } else if (occ < free_thresh) {
        out = 0;
      }
      raster.data[static_cast<std::size_t>(pgm.height - 1 - row) * pgm.width + column] = out;
    }
  }
  return raster;
}

void writeMapServerMap(const OccupancyRaster& raster, const std::string& yaml_path,
                       const MapSaveThresholds& thresholds) {
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.data.size() != static_cast<std::size_t>(raster.width) * raster.height) {
    throw MapIoError(yaml_path + ": cannot write an empty or inconsistent raster");
  }
  std::string pgm_path = yaml_path;
  const auto dot = pgm_path.find_last_of('.');
  if (dot != std::string::npos && dot > pgm_path.find_last_of('/') + 1) pgm_path.resize(dot);
  pgm_path += ".pgm";

  std::ofstream pgm(pgm_path, std::ios::binary);
  if (!pgm) throw MapIoError(pgm_path + ": cannot write");
  pgm << "P5\n# CREATOR: fusion_core map_server_io " << raster.resolution << " m/pix\n"
      << raster.width << ' ' << raster.height << "\n255\n";
  std::string row_bytes(static_cast<std::size_t>(raster.width), '\0');
  for (int row = raster.height - 1; row >= 0; --row) {
    for (int column = 0; column < raster.width; ++column) {
      const int v = raster.at(column, row);
      unsigned char pixel = 205;  // map_saver order: free first, then occupied
      if (v >= 0 && v <= thresholds.free_percent) {
        pixel = 254;
      } else if (v >= thresholds.occupied_percent) {
        pixel = 0;
      }
      row_bytes[static_cast<std::size_t>(column)] = static_cast<char>(pixel);
    }
    pgm.write(row_bytes.data(), static_cast<std::streamsize>(row_bytes.size()));
  }
  if (!pgm) throw MapIoError(pgm_path + ": write failed");

  std::ofstream yaml(yaml_path);
  if (!yaml) throw MapIoError(yaml_path + ": cannot write");
  yaml.precision(9);
  yaml << "image: " << baseName(pgm_path) << "\nresolution: " << raster.resolution << "\norigin: ["
       << raster.origin_x << ", " << raster.origin_y << ", 0.0]\n"
       << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!yaml) throw MapIoError(yaml_path + ": write failed");
}

}  // namespace fusion_core::environment
