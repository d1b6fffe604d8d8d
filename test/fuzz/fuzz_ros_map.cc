// libFuzzer target: the ROS map_server loader (YAML, then the PGM image it
// names). The input is the YAML text, a NUL byte, then the image bytes; both
// are written to a private temporary folder as map.yaml and map.pgm (seeds name
// `image: map.pgm`) and loaded with LoadRosMap. A grid that loads is also
// turned into occupied boxes, as the planner does.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "collision/occupancy_map.h"

namespace {

const std::string& Folder() {
  static const std::string folder = [] {
    char tmpl[] = "/tmp/tebvs-fuzz-map-XXXXXX";
    const char* made = mkdtemp(tmpl);
    if (made == nullptr) std::abort();
    return std::string(made);
  }();
  return folder;
}

void Write(const std::string& path, const char* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* bytes = reinterpret_cast<const char*>(data);
  size_t split = 0;
  while (split < size && bytes[split] != '\0') ++split;
  const std::string yaml = Folder() + "/map.yaml";
  Write(yaml, bytes, split);
  const size_t image_start = split < size ? split + 1 : size;
  Write(Folder() + "/map.pgm", bytes + image_start, size - image_start);
  tebvs::StatusOr<tebvs::OccupancyGrid> grid = tebvs::LoadRosMap(yaml);
  if (grid.ok()) {
    volatile size_t boxes = tebvs::OccupiedBoxes(*grid, true).size();
    (void)boxes;
  }
  return 0;
}
