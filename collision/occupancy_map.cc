// map_server YAML + PGM loading (yaml-cpp), grids, occupied boxes.
#include "collision/occupancy_map.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace tebvs {

bool OccupancyGrid::CellOf(double x, double y, int* col, int* row) const {
  const double c = std::floor((x - origin.x) / resolution);
  const double r = std::floor((y - origin.y) / resolution);
  if (c < 0 || r < 0 || c >= width || r >= height) return false;
  *col = static_cast<int>(c);
  *row = static_cast<int>(r);
  return true;
}

OccupancyGrid GridFromSpec(const MapSpec& spec) {
  OccupancyGrid g;
  static_cast<MapSpec&>(g) = spec;
  return g;
}

namespace {

// Reads a PGM header token, skipping whitespace and # comments.
bool Token(std::istream& in, std::string* out) {
  out->clear();
  int ch;
  while ((ch = in.get()) != EOF) {
    if (ch == '#') {
      while ((ch = in.get()) != EOF && ch != '\n') {
      }
      continue;
    }
    if (!std::isspace(ch)) break;
  }
  if (ch == EOF) return false;
  out->push_back(static_cast<char>(ch));
  while ((ch = in.peek()) != EOF && !std::isspace(ch) && ch != '#') {
    out->push_back(static_cast<char>(in.get()));
  }
  return true;
}

Status ReadPgm(const std::string& path, int* width, int* height,
               std::vector<int>* pixels) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFoundError(path + ": cannot open image");
  std::string magic, w, h, maxval;
  if (!Token(in, &magic) || (magic != "P5" && magic != "P2")) {
    return InvalidArgumentError(path + ": expected a PGM image (P5 or P2)");
  }
  if (!Token(in, &w) || !Token(in, &h) || !Token(in, &maxval)) {
    return InvalidArgumentError(path + ": truncated PGM header");
  }
  // Whole tokens only: "640x" is not a width.
  auto number = [](const std::string& t) {
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    return end == t.c_str() + t.size() ? v : -1;
  };
  const long iw = number(w), ih = number(h), imax = number(maxval);
  if (iw <= 0 || ih <= 0 || iw > 100000 || ih > 100000 || imax <= 0 ||
      imax > 65535) {
    return InvalidArgumentError(path + ": bad PGM size or maxval");
  }
  *width = static_cast<int>(iw);
  *height = static_cast<int>(ih);
  const size_t n = static_cast<size_t>(iw) * static_cast<size_t>(ih);
  if (magic == "P5") in.get();  // the single whitespace after maxval
  // The pixels must be in the file before anything is allocated for them: a
  // header that claims 64777 x 77777 pixels in a 142-byte file otherwise asks
  // for 20 GB (found by test/fuzz/fuzz_ros_map).
  const std::streampos here = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff left = in.tellg() - here;
  in.seekg(here);
  const int bytes = imax < 256 ? 1 : 2;
  // P2: at least one character per pixel.
  const size_t needed = magic == "P5" ? n * bytes : n;
  if (here < 0 || left < 0 || static_cast<size_t>(left) < needed) {
    return InvalidArgumentError(path + ": image data shorter than " +
                                std::to_string(iw) + " x " +
                                std::to_string(ih));
  }
  pixels->assign(n, 0);
  char* end = nullptr;
  if (magic == "P5") {
    std::vector<unsigned char> raw(n * bytes);
    in.read(reinterpret_cast<char*>(raw.data()),
            static_cast<std::streamsize>(raw.size()));
    if (static_cast<size_t>(in.gcount()) != raw.size()) {
      return InvalidArgumentError(path + ": image data shorter than " +
                                  std::to_string(iw) + " x " +
                                  std::to_string(ih));
    }
    for (size_t i = 0; i < n; ++i) {
      const int v = bytes == 1 ? raw[i] : (raw[2 * i] << 8) | raw[2 * i + 1];
      (*pixels)[i] = static_cast<int>(std::lround(255.0 * v / imax));
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      std::string t;
      if (!Token(in, &t))
        return InvalidArgumentError(path + ": image data too short");
      (*pixels)[i] = static_cast<int>(
          std::lround(255.0 * std::strtol(t.c_str(), &end, 10) / imax));
    }
  }
  return Status::Ok();
}

}  // namespace

StatusOr<OccupancyGrid> LoadRosMap(const std::string& yaml_path) {
  YAML::Node y;
  try {
    y = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    return NotFoundError(yaml_path + ": cannot open map file");
  } catch (const YAML::Exception& e) {
    return InvalidArgumentError(yaml_path + ": invalid YAML: " + e.what());
  }
  if (!y.IsMap())
    return InvalidArgumentError(yaml_path +
                                ": expected a map_server YAML mapping");
  std::string image;
  double resolution = 0, occupied = 0.65, free_t = 0.196;
  int negate = 0;
  std::vector<double> origin;
  try {
    for (const char* key : {"image", "resolution", "origin"}) {
      if (!y[key])
        return InvalidArgumentError(yaml_path + ": missing key '" + key + "'");
    }
    image = y["image"].as<std::string>();
    resolution = y["resolution"].as<double>();
    origin = y["origin"].as<std::vector<double>>();
    if (y["negate"]) negate = y["negate"].as<int>();
    if (y["occupied_thresh"]) occupied = y["occupied_thresh"].as<double>();
    if (y["free_thresh"]) free_t = y["free_thresh"].as<double>();
    if (y["mode"] && y["mode"].as<std::string>() != "trinary") {
      return InvalidArgumentError(yaml_path +
                                  ": mode: only 'trinary' maps are supported");
    }
  } catch (const YAML::Exception& e) {
    return InvalidArgumentError(yaml_path + ": wrong type: " + e.what());
  }
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    return InvalidArgumentError(yaml_path + ": resolution: must be > 0");
  }
  if (origin.size() != 3 || !std::isfinite(origin[0]) ||
      !std::isfinite(origin[1])) {
    return InvalidArgumentError(yaml_path + ": origin: expected [x, y, yaw]");
  }
  if (std::abs(origin[2]) > 1e-9) {
    return InvalidArgumentError(
        yaml_path + ": origin: a rotated map (yaw != 0) is not supported");
  }
  if (!(free_t >= 0 && free_t < occupied && occupied <= 1)) {
    return InvalidArgumentError(
        yaml_path + ": expected 0 <= free_thresh < occupied_thresh <= 1");
  }
  const size_t slash = yaml_path.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? "." : yaml_path.substr(0, slash);
  const std::string image_path =
      image.empty() || image[0] == '/' ? image : dir + "/" + image;
  int w = 0, h = 0;
  std::vector<int> pixels;
  Status s = ReadPgm(image_path, &w, &h, &pixels);
  if (!s.ok()) return s;
  OccupancyGrid g;
  g.resolution = resolution;
  g.origin = {origin[0], origin[1]};
  g.width = w;
  g.height = h;
  g.data.resize(pixels.size());
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const int p = pixels[static_cast<size_t>(h - 1 - r) * w +
                           c];  // top image row = max y
      const double occ = negate ? p / 255.0 : (255 - p) / 255.0;
      g.data[static_cast<size_t>(r) * w + c] =
          occ > occupied ? 100 : (occ < free_t ? 0 : -1);
    }
  }
  return g;
}

std::vector<ConvexShape> OccupiedBoxes(const OccupancyGrid& g,
                                       bool unknown_is_occupied) {
  std::vector<ConvexShape> boxes;
  auto occupied = [&](int c, int r) {
    const int v = g.At(c, r);
    return v >= 65 || (unknown_is_occupied && v < 0);
  };
  for (int r = 0; r < g.height; ++r) {
    int c = 0;
    while (c < g.width) {
      if (!occupied(c, r)) {
        ++c;
        continue;
      }
      const int start = c;
      while (c < g.width && occupied(c, r)) ++c;
      const double x0 = g.origin.x + start * g.resolution,
                   x1 = g.origin.x + c * g.resolution;
      const double y0 = g.origin.y + r * g.resolution, y1 = y0 + g.resolution;
      boxes.push_back({{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 0.0});
    }
  }
  return boxes;
}

}  // namespace tebvs
