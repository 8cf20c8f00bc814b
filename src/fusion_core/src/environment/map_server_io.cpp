#include "fusion_core/environment/map_server_io.h"

#include <yaml-cpp/yaml.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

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

// A decoded image: 8-bit channels, row 0 = top. Grey PGMs keep their maxval.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  bool has_alpha = false;
  int maxval = 255;
  std::vector<int> samples;  // width * height * channels, row-major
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

// A .pgm file or P2/P5 magic: read here (exact maxval scaling, clear errors); else OpenCV.
bool isPgm(const std::string& path) {
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".pgm") == 0) return true;
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {0, 0};
  in.read(magic, 2);
  return in && magic[0] == 'P' && (magic[1] == '2' || magic[1] == '5');
}

Image readImage(const std::string& path) {
  Image image;
  if (isPgm(path)) {
    Pgm pgm = readPgm(path);
    image.width = pgm.width;
    image.height = pgm.height;
    image.maxval = pgm.maxval;
    image.samples = std::move(pgm.pixels);
    return image;
  }
  if (!std::ifstream(path)) throw MapIoError(path + ": cannot open image");
  cv::Mat mat;
  try {
    mat = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw MapIoError(path + ": cannot decode image: " + e.what());
  }
  if (mat.empty()) throw MapIoError(path + ": not a PGM (P5 or P2) nor an image OpenCV decodes");
  if (mat.depth() != CV_8U) throw MapIoError(path + ": only 8-bit images are supported");
  image.width = mat.cols;
  image.height = mat.rows;
  image.channels = mat.channels();
  image.has_alpha = image.channels == 2 || image.channels == 4;
  image.samples.resize(static_cast<std::size_t>(mat.total()) * image.channels);
  std::size_t k = 0;
  for (int row = 0; row < mat.rows; ++row) {
    const unsigned char* p = mat.ptr<unsigned char>(row);
    for (int i = 0; i < mat.cols * image.channels; ++i) image.samples[k++] = p[i];
  }
  return image;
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

std::string withExtension(const std::string& path, const std::string& extension) {
  std::string out = path;
  const auto dot = out.find_last_of('.');
  const auto slash = out.find_last_of('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash + 1)) {
    out.resize(dot);
  }
  return out + extension;
}

void checkRaster(const OccupancyRaster& raster, const std::string& yaml_path) {
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.data.size() != static_cast<std::size_t>(raster.width) * raster.height) {
    throw MapIoError(yaml_path + ": cannot write an empty or inconsistent raster");
  }
}

void writeYaml(const OccupancyRaster& raster, const std::string& yaml_path,
               const std::string& image_path, const std::string& tail) {
  std::ofstream yaml(yaml_path);
  if (!yaml) throw MapIoError(yaml_path + ": cannot write");
  yaml.precision(9);
  yaml << "image: " << baseName(image_path) << "\nresolution: " << raster.resolution
       << "\norigin: [" << raster.origin_x << ", " << raster.origin_y << ", 0.0]\n"
       << tail;
  if (!yaml) throw MapIoError(yaml_path + ": write failed");
}

}  // namespace

void MapServerInterpretation::validate(const std::string& where) const {
  if (!(free_thresh >= 0.0 && free_thresh < occupied_thresh && occupied_thresh <= 1.0)) {
    throw std::invalid_argument(where + "need 0 <= free_thresh < occupied_thresh <= 1");
  }
}

MapServerMode parseMapServerMode(const std::string& text) {
  if (text == "trinary") return MapServerMode::kTrinary;
  if (text == "scale") return MapServerMode::kScale;
  throw std::invalid_argument("mode must be trinary or scale, got '" + text + "'");
}

const char* mapServerModeName(MapServerMode mode) {
  return mode == MapServerMode::kScale ? "scale" : "trinary";
}

std::int8_t mapServerValue(double occ, const MapServerInterpretation& how, bool transparent) {
  if (occ > how.occupied_thresh) return 100;
  if (occ < how.free_thresh) return 0;
  if (how.mode == MapServerMode::kTrinary || transparent) return OccupancyRaster::kUnknown;
  const double ratio = (occ - how.free_thresh) / (how.occupied_thresh - how.free_thresh);
  return static_cast<std::int8_t>(99.0 * ratio);  // map_server truncates
}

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
  MapServerInterpretation how;
  how.occupied_thresh = required<double>(root, "occupied_thresh", yaml_path);
  how.free_thresh = required<double>(root, "free_thresh", yaml_path);
  const int negate = root["negate"] ? required<int>(root, "negate", yaml_path) : 0;
  if (root["mode"]) {
    try {
      how.mode = parseMapServerMode(required<std::string>(root, "mode", yaml_path));
    } catch (const std::invalid_argument& e) {
      throw MapIoError(yaml_path + ": " + e.what());
    }
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw MapIoError(yaml_path + ": resolution must be positive");
  }
  if (origin.size() != 3 || !std::isfinite(origin[0]) || !std::isfinite(origin[1])) {
    throw MapIoError(yaml_path + ": origin must be [x, y, yaw]");
  }
  if (std::fabs(origin[2]) > 1e-9) {
    throw MapIoError(yaml_path + ": rotated maps (origin yaw != 0) are not supported");
  }
  try {
    how.validate();
  } catch (const std::invalid_argument& e) {
    throw MapIoError(yaml_path + ": " + e.what());
  }
  if (negate != 0 && negate != 1) throw MapIoError(yaml_path + ": negate must be 0 or 1");
  const std::string image_path =
      image.empty() || image[0] == '/' ? image : directoryOf(yaml_path) + image;
  const Image img = readImage(image_path);

  OccupancyRaster raster;
  raster.resolution = resolution;
  raster.origin_x = origin[0];
  raster.origin_y = origin[1];
  raster.width = img.width;
  raster.height = img.height;
  raster.data.resize(static_cast<std::size_t>(img.width) * img.height);
  // map_server: in trinary mode (or without alpha) every channel is averaged, alpha included.
  const int averaged =
      how.mode == MapServerMode::kTrinary || !img.has_alpha ? img.channels : img.channels - 1;
  for (int row = 0; row < img.height; ++row) {
    for (int column = 0; column < img.width; ++column) {
      const int* p =
          &img.samples[(static_cast<std::size_t>(row) * img.width + column) * img.channels];
      double sum = 0.0;
      for (int k = 0; k < averaged; ++k) sum += p[k];
      double value = sum / averaged * 255.0 / img.maxval;
      if (negate) value = 255.0 - value;
      const bool transparent = img.has_alpha && p[img.channels - 1] == 0;
      raster.data[static_cast<std::size_t>(img.height - 1 - row) * img.width + column] =
          mapServerValue((255.0 - value) / 255.0, how, transparent);
    }
  }
  return raster;
}

void writeMapServerMap(const OccupancyRaster& raster, const std::string& yaml_path,
                       const MapSaveThresholds& thresholds) {
  checkRaster(raster, yaml_path);
  const std::string pgm_path = withExtension(yaml_path, ".pgm");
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
  writeYaml(raster, yaml_path, pgm_path, "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

void writeMapServerScaleMap(const OccupancyRaster& probability, const std::string& yaml_path,
                            const MapServerInterpretation& thresholds) {
  checkRaster(probability, yaml_path);
  try {
    thresholds.validate();
  } catch (const std::invalid_argument& e) {
    throw MapIoError(yaml_path + ": " + e.what());
  }
  const std::string png_path = withExtension(yaml_path, ".png");
  const auto unknown_grey = static_cast<unsigned char>(
      std::lround(255.0 * (1.0 - 0.5 * (thresholds.occupied_thresh + thresholds.free_thresh))));
  cv::Mat image(probability.height, probability.width, CV_8UC4);
  for (int row = 0; row < probability.height; ++row) {
    for (int column = 0; column < probability.width; ++column) {
      const int v = probability.at(column, row);
      cv::Vec4b& px = image.at<cv::Vec4b>(probability.height - 1 - row, column);
      if (v < 0 || v > 100) {
        px = cv::Vec4b(unknown_grey, unknown_grey, unknown_grey, 0);
      } else {
        const auto grey = static_cast<unsigned char>(std::lround(2.55 * (100 - v)));
        px = cv::Vec4b(grey, grey, grey, 255);
      }
    }
  }
  bool written = false;
  try {
    written = cv::imwrite(png_path, image);
  } catch (const cv::Exception&) {
  }
  if (!written) throw MapIoError(png_path + ": cannot write");
  std::ostringstream tail;
  tail.precision(9);
  tail << "mode: scale\nnegate: 0\noccupied_thresh: " << thresholds.occupied_thresh
       << "\nfree_thresh: " << thresholds.free_thresh << "\n";
  writeYaml(probability, yaml_path, png_path, tail.str());
}

}  // namespace fusion_core::environment
