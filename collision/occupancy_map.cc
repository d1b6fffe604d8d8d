// map_server YAML + PGM loading (yaml-cpp), grids, occupied boxes.
#include "collision/occupancy_map.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>

#include "core/file_io.h"
#include "core/validate.h"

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

// Reads a PGM token at `*pos`, skipping whitespace and # comments.
bool Token(const std::string& in, size_t* pos, std::string* out) {
  out->clear();
  size_t& i = *pos;
  while (i < in.size()) {
    if (in[i] == '#') {
      while (i < in.size() && in[i] != '\n') ++i;
      continue;
    }
    if (!std::isspace(static_cast<unsigned char>(in[i]))) break;
    ++i;
  }
  if (i >= in.size()) return false;
  while (i < in.size() && !std::isspace(static_cast<unsigned char>(in[i])) &&
         in[i] != '#') {
    out->push_back(in[i++]);
    if (out->size() > 32) return true;  // no number is this long: rejected
  }
  return true;
}

// A whole token of decimal digits and its value, or -1.
long Number(const std::string& t) {
  if (t.empty() || t.size() > 9) return -1;
  long v = 0;
  for (char c : t) {
    if (c < '0' || c > '9') return -1;
    v = v * 10 + (c - '0');
  }
  return v;
}

// A PGM header: its tokens as read and their values.
struct PgmHeader {
  std::string magic, w, h, maxval;
  long iw = 0, ih = 0, imax = 0;
};

// Reads and checks the header (magic, size, maxval, the map cell limit);
// `*pos` ends after maxval.
Status ReadPgmHeader(const std::string& bytes, const std::string& name,
                     size_t* pos, PgmHeader* hd) {
  if (!Token(bytes, pos, &hd->magic) ||
      (hd->magic != "P5" && hd->magic != "P2")) {
    return InvalidArgumentError(name + ": expected a PGM image (P5 or P2)");
  }
  if (!Token(bytes, pos, &hd->w) || !Token(bytes, pos, &hd->h) ||
      !Token(bytes, pos, &hd->maxval)) {
    return InvalidArgumentError(name + ": truncated PGM header");
  }
  hd->iw = Number(hd->w);
  hd->ih = Number(hd->h);
  hd->imax = Number(hd->maxval);
  const long iw = hd->iw, ih = hd->ih, imax = hd->imax;
  if (iw <= 0 || ih <= 0 || iw > 100000 || ih > 100000 || imax <= 0 ||
      imax > 65535) {
    return InvalidArgumentError(name + ": bad PGM size or maxval");
  }
  const size_t n = static_cast<size_t>(iw) * static_cast<size_t>(ih);
  if (n > ProblemLimits::kMaxMapCells) {
    return InvalidArgumentError(name + ": " + hd->w + " x " + hd->h +
                                " pixels, more than the " +
                                std::to_string(ProblemLimits::kMaxMapCells) +
                                " map cells allowed (docs/formats.md, Limits)");
  }
  return Status::Ok();
}

// P5 pixels (1 or 2 bytes each, big-endian) at `pos`, scaled to 0..255.
Status ReadBinaryPixels(const std::string& bytes, size_t pos,
                        const std::string& name, const PgmHeader& hd,
                        int nbytes, std::vector<int>* pixels) {
  const size_t n = pixels->size();
  const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
  for (size_t i = 0; i < n; ++i) {
    const int v = nbytes == 1 ? raw[i] : (raw[2 * i] << 8) | raw[2 * i + 1];
    if (v > hd.imax) {
      return InvalidArgumentError(name + ": pixel " + std::to_string(i) +
                                  " is " + std::to_string(v) +
                                  ", above maxval " + hd.maxval);
    }
    (*pixels)[i] = static_cast<int>(std::lround(255.0 * v / hd.imax));
  }
  return Status::Ok();
}

// P2 pixels (decimal tokens) from `pos`, scaled to 0..255.
Status ReadPlainPixels(const std::string& bytes, size_t pos,
                       const std::string& name, const PgmHeader& hd,
                       const std::string& size_text, std::vector<int>* pixels) {
  const size_t n = pixels->size();
  std::string t;
  for (size_t i = 0; i < n; ++i) {
    if (!Token(bytes, &pos, &t))
      return InvalidArgumentError(name + ": image data shorter than " +
                                  size_text);
    const long v = Number(t);
    if (v < 0 || v > hd.imax) {
      return InvalidArgumentError(
          name + ": pixel " + std::to_string(i) + ": expected a whole number " +
          "0.." + hd.maxval + ", got '" + ClipForMessage(t, 32) + "'");
    }
    (*pixels)[i] = static_cast<int>(std::lround(255.0 * v / hd.imax));
  }
  return Status::Ok();
}

}  // namespace

Status ParsePgm(const std::string& bytes, const std::string& name, int* width,
                int* height, std::vector<int>* pixels) {
  size_t pos = 0;
  PgmHeader hd;
  if (Status s = ReadPgmHeader(bytes, name, &pos, &hd); !s.ok()) return s;
  const long iw = hd.iw, ih = hd.ih, imax = hd.imax;
  const size_t n = static_cast<size_t>(iw) * static_cast<size_t>(ih);
  *width = static_cast<int>(iw);
  *height = static_cast<int>(ih);
  if (hd.magic == "P5") ++pos;  // the single whitespace after maxval
  // The pixels must be in the file before anything is allocated for them: a
  // header that claims 64777 x 77777 pixels in a 142-byte file otherwise asks
  // for 20 GB (found by test/fuzz/fuzz_ros_map).
  const size_t left = pos <= bytes.size() ? bytes.size() - pos : 0;
  const int nbytes = imax < 256 ? 1 : 2;
  // P2: at least one character per pixel.
  const size_t needed = hd.magic == "P5" ? n * nbytes : n;
  const std::string size_text = std::to_string(iw) + " x " + std::to_string(ih);
  if (left < needed) {
    return InvalidArgumentError(name + ": image data shorter than " +
                                size_text);
  }
  pixels->assign(n, 0);
  if (hd.magic == "P5") {
    return ReadBinaryPixels(bytes, pos, name, hd, nbytes, pixels);
  }
  return ReadPlainPixels(bytes, pos, name, hd, size_text, pixels);
}

namespace {

// The map_server YAML's fields this loader reads, with their defaults.
struct MapYaml {
  std::string image;
  double resolution = 0, occupied = 0.65, free_t = 0.196;
  int negate = 0;
  std::vector<double> origin;
};

// Reads the YAML file's keys (present and of the right type).
Status ReadMapYaml(const std::string& yaml_path, MapYaml* m) {
  StatusOr<std::string> text =
      ReadFileLimited(yaml_path, kMaxJsonFileBytes, "map file");
  if (!text.ok()) return text.status();
  YAML::Node y;
  try {
    y = YAML::Load(*text);
  } catch (const YAML::Exception& e) {
    return InvalidArgumentError(yaml_path + ": invalid YAML: " + e.what());
  }
  if (!y.IsMap())
    return InvalidArgumentError(yaml_path +
                                ": expected a map_server YAML mapping");
  try {
    for (const char* key : {"image", "resolution", "origin"}) {
      if (!y[key])
        return InvalidArgumentError(yaml_path + ": missing key '" + key + "'");
    }
    m->image = y["image"].as<std::string>();
    m->resolution = y["resolution"].as<double>();
    m->origin = y["origin"].as<std::vector<double>>();
    if (y["negate"]) m->negate = y["negate"].as<int>();
    if (y["occupied_thresh"]) m->occupied = y["occupied_thresh"].as<double>();
    if (y["free_thresh"]) m->free_t = y["free_thresh"].as<double>();
    if (y["mode"] && y["mode"].as<std::string>() != "trinary") {
      return InvalidArgumentError(yaml_path +
                                  ": mode: only 'trinary' maps are supported");
    }
  } catch (const YAML::Exception& e) {
    return InvalidArgumentError(yaml_path + ": wrong type: " + e.what());
  }
  return Status::Ok();
}

// Checks the YAML's values: resolution, an unrotated origin, thresholds.
Status CheckMapYaml(const std::string& yaml_path, const MapYaml& m) {
  if (!(m.resolution > 0) || !std::isfinite(m.resolution)) {
    return InvalidArgumentError(yaml_path + ": resolution: must be > 0");
  }
  if (m.origin.size() != 3 || !std::isfinite(m.origin[0]) ||
      !std::isfinite(m.origin[1])) {
    return InvalidArgumentError(yaml_path + ": origin: expected [x, y, yaw]");
  }
  if (std::abs(m.origin[2]) > 1e-9) {
    return InvalidArgumentError(
        yaml_path + ": origin: a rotated map (yaw != 0) is not supported");
  }
  if (!(m.free_t >= 0 && m.free_t < m.occupied && m.occupied <= 1)) {
    return InvalidArgumentError(
        yaml_path + ": expected 0 <= free_thresh < occupied_thresh <= 1");
  }
  return Status::Ok();
}

// The grid of a w x h image (top row first) by the YAML's trinary thresholds.
OccupancyGrid TrinaryGrid(const MapYaml& m, int w, int h,
                          const std::vector<int>& pixels) {
  OccupancyGrid g;
  g.resolution = m.resolution;
  g.origin = {m.origin[0], m.origin[1]};
  g.width = w;
  g.height = h;
  g.data.resize(pixels.size());
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const int p = pixels[static_cast<size_t>(h - 1 - r) * w +
                           c];  // top image row = max y
      const double occ = m.negate ? p / 255.0 : (255 - p) / 255.0;
      g.data[static_cast<size_t>(r) * w + c] =
          occ > m.occupied ? 100 : (occ < m.free_t ? 0 : -1);
    }
  }
  return g;
}

}  // namespace

StatusOr<OccupancyGrid> LoadRosMap(const std::string& yaml_path,
                                   std::string* image_path_out) {
  MapYaml m;
  if (Status s = ReadMapYaml(yaml_path, &m); !s.ok()) return s;
  if (Status s = CheckMapYaml(yaml_path, m); !s.ok()) return s;
  const std::string& image = m.image;
  const size_t slash = yaml_path.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? "." : yaml_path.substr(0, slash);
  const std::string image_path =
      image.empty() || image[0] == '/' ? image : dir + "/" + image;
  if (image_path_out != nullptr) *image_path_out = image_path;
  StatusOr<std::string> bytes =
      ReadFileLimited(image_path, kMaxImageFileBytes, "image");
  if (!bytes.ok()) return bytes.status();
  int w = 0, h = 0;
  std::vector<int> pixels;
  Status s = ParsePgm(*bytes, image_path, &w, &h, &pixels);
  if (!s.ok()) return s;
  OccupancyGrid g = TrinaryGrid(m, w, h, pixels);
  if (Status v = ValidateMapGrid(g, yaml_path); !v.ok()) return v;
  return g;
}

Status LoadMapFiles(Problem* problem, std::vector<std::string>* read) {
  if (!problem->map || problem->map->yaml_path.empty()) return Status::Ok();
  std::string image;
  if (read != nullptr) read->push_back(problem->map->yaml_path);
  StatusOr<OccupancyGrid> grid = LoadRosMap(problem->map->yaml_path, &image);
  if (read != nullptr && !image.empty()) read->push_back(image);
  if (!grid.ok()) return grid.status();
  problem->map = static_cast<const MapSpec&>(*grid);
  return Status::Ok();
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
