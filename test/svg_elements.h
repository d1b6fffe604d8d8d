// Reading back the SVG plots tebvs writes (sim/svg.h), for tests: elements by
// tag and class with their attributes, and the legend entries. A plain scan
// (no std::regex: GCC 12 warns inside <regex> in sanitizer builds).
#ifndef TEBVS_TEST_SVG_ELEMENTS_H_
#define TEBVS_TEST_SVG_ELEMENTS_H_

#include <map>
#include <string>
#include <vector>

namespace tebvs_test {

// The attributes of one start tag ("<rect a=\"1\" b=\"2\"/>").
inline std::map<std::string, std::string> SvgAttributes(
    const std::string& tag) {
  std::map<std::string, std::string> out;
  size_t at = tag.find(' ');
  while (at != std::string::npos) {
    const size_t eq = tag.find("=\"", at);
    if (eq == std::string::npos) break;
    const size_t end = tag.find('"', eq + 2);
    if (end == std::string::npos) break;
    const size_t name = tag.find_last_of(' ', eq) + 1;
    out[tag.substr(name, eq - name)] = tag.substr(eq + 2, end - eq - 2);
    at = end + 1;
  }
  return out;
}

// The attributes of each <`tag` ...> element whose class starts with `cls`.
inline std::vector<std::map<std::string, std::string>> SvgElements(
    const std::string& svg, const std::string& tag, const std::string& cls) {
  std::vector<std::map<std::string, std::string>> out;
  const std::string open = "<" + tag + " ";
  for (size_t at = svg.find(open); at != std::string::npos;
       at = svg.find(open, at + 1)) {
    const size_t end = svg.find('>', at);
    if (end == std::string::npos) break;
    std::map<std::string, std::string> attrs =
        SvgAttributes(svg.substr(at, end - at));
    const auto c = attrs.find("class");
    if (c != attrs.end() && c->second.compare(0, cls.size(), cls) == 0)
      out.push_back(std::move(attrs));
  }
  return out;
}

// The texts of the legend entries (<text class="legend" ...>label</text>), in
// order. Labels are XML-escaped in the file and returned as written.
inline std::vector<std::string> SvgLegendEntries(const std::string& svg) {
  std::vector<std::string> out;
  const std::string open = "<text class=\"legend\"";
  for (size_t at = svg.find(open); at != std::string::npos;
       at = svg.find(open, at + 1)) {
    const size_t start = svg.find('>', at) + 1;
    out.push_back(svg.substr(start, svg.find("</text>", start) - start));
  }
  return out;
}

}  // namespace tebvs_test

#endif  // TEBVS_TEST_SVG_ELEMENTS_H_
