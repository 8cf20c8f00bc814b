#include "robot_sim/grid/map_file.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace robot_sim {
namespace {

std::runtime_error fileError(const std::string& path, const std::string& what) {
  return std::runtime_error(path + ": " + what);
}

// Next whitespace-separated token of a PGM header, skipping '#' comments.
std::string headerToken(std::istream& in) {
  std::string token;
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
      continue;
    }
    if (std::isspace(c)) {
      if (!token.empty()) break;
      continue;
    }
    token.push_back(static_cast<char>(c));
  }
  return token;
}

int headerInt(std::istream& in, const std::string& path, const char* what) {
  const std::string token = headerToken(in);
  try {
    std::size_t used = 0;
    const int value = std::stoi(token, &used);
    if (used != token.size()) throw std::invalid_argument(token);
    return value;
  } catch (const std::exception&) {
    throw fileError(path, std::string("bad PGM ") + what + " '" + token + "'");
  }
}

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

}  // namespace

GrayImage readPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, "cannot open");
  const std::string magic = headerToken(in);
  if (magic != "P5" && magic != "P2") throw fileError(path, "not a PGM (magic '" + magic + "')");
  GrayImage image;
  image.width = headerInt(in, path, "width");
  image.height = headerInt(in, path, "height");
  const int maxval = headerInt(in, path, "maxval");
  if (image.width <= 0 || image.height <= 0 || image.width > 100000 || image.height > 100000)
    throw fileError(path, "bad PGM size");
  if (maxval <= 0 || maxval > 255) throw fileError(path, "only 8-bit PGM is supported");
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  image.pixels.resize(n);
  if (magic == "P5") {
    in.read(reinterpret_cast<char*>(image.pixels.data()), static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in.gcount()) != n) throw fileError(path, "truncated PGM data");
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const int v = headerInt(in, path, "pixel");
      if (v < 0 || v > maxval) throw fileError(path, "PGM pixel out of range");
      image.pixels[i] = static_cast<uint8_t>(v);
    }
  }
  if (maxval != 255)
    for (auto& p : image.pixels) p = static_cast<uint8_t>(std::lround(p * 255.0 / maxval));
  return image;
}

void writePgm(const std::string& path, const GrayImage& image) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw fileError(path, "cannot write");
  out << "P5\n" << image.width << " " << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
}

OccupancyGrid loadMapYaml(const std::string& yaml_path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw fileError(yaml_path, e.what());
  }
  auto required = [&](const char* key) {
    if (!doc[key]) throw fileError(yaml_path, std::string("missing key '") + key + "'");
    return doc[key];
  };
  std::string image_path;
  double resolution = 0.0, occupied_thresh = 0.65, free_thresh = 0.196;
  std::vector<double> origin;
  bool negate = false;
  std::string mode = "trinary";
  try {
    image_path = required("image").as<std::string>();
    resolution = required("resolution").as<double>();
    origin = required("origin").as<std::vector<double>>();
    if (doc["negate"]) negate = doc["negate"].as<int>() != 0;
    if (doc["occupied_thresh"]) occupied_thresh = doc["occupied_thresh"].as<double>();
    if (doc["free_thresh"]) free_thresh = doc["free_thresh"].as<double>();
    if (doc["mode"]) mode = doc["mode"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw fileError(yaml_path, std::string("bad value: ") + e.what());
  }
  if (origin.size() != 3) throw fileError(yaml_path, "origin must be [x, y, yaw]");
  if (std::abs(origin[2]) > 1e-9)
    throw fileError(yaml_path, "a rotated origin (yaw != 0) is not supported");
  if (!(resolution > 0.0)) throw fileError(yaml_path, "resolution must be positive");
  if (!(free_thresh >= 0.0 && free_thresh < occupied_thresh && occupied_thresh <= 1.0))
    throw fileError(yaml_path, "need 0 <= free_thresh < occupied_thresh <= 1");
  if (mode != "trinary" && mode != "scale")
    throw fileError(yaml_path, "mode '" + mode + "' is not supported (trinary, scale)");
  if (image_path.empty()) throw fileError(yaml_path, "empty image path");
  if (image_path[0] != '/') image_path = folderOf(yaml_path) + "/" + image_path;

  const GrayImage image = readPgm(image_path);
  OccupancyGrid grid(GridGeometry(resolution, {origin[0], origin[1]}, image.width, image.height),
                     CellState::kUnknown);
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      const double p = image.pixels[static_cast<std::size_t>(row) * image.width + col];
      const double occ = negate ? p / 255.0 : (255.0 - p) / 255.0;
      CellState s = CellState::kUnknown;
      if (occ > occupied_thresh)
        s = CellState::kOccupied;
      else if (occ < free_thresh)
        s = CellState::kFree;
      grid.set({col, image.height - 1 - row}, s);
    }
  }
  return grid;
}

}  // namespace robot_sim
