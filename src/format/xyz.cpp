// XYZ / CSV text: a point per line, x y z first.
#include <string>
#include <string_view>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/format/point_cloud.hpp"
#include "format/file_stream.hpp"
#include "format/point_batch.hpp"
#include "format/text_numbers.hpp"

namespace arena::pointcloud {

CloudInfo readXyz(const std::string& path, const PointSink& sink) {
  detail::FileStream in(path, "xyz");
  CloudInfo info;
  info.path = path;
  info.format = Format::xyz;
  info.version = "text";
  detail::PointBatch batch(sink, info);
  std::string line;
  std::vector<std::string_view> tokens;
  bool first = true;
  while (in.readLine(line)) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    if (line[start] == '#' || line.compare(start, 2, "//") == 0) continue;
    detail::splitTokens(line, " \t,;", tokens);
    if (tokens.empty()) continue;  // separators only
    double v[3];
    bool numeric = tokens.size() >= 3;
    for (int a = 0; a < 3 && numeric; ++a) numeric = detail::parseNumber(tokens[a], v[a]);
    if (!numeric) {
      double ignored = 0.0;
      if (first && !detail::parseNumber(tokens[0], ignored)) {  // a header line ("x,y,z,intensity")
        first = false;
        continue;
      }
      in.failAtLine("expected x y z (three numbers first), found '" + line.substr(0, 80) + "'");
    }
    first = false;
    Point p;
    p.x = v[0];
    p.y = v[1];
    p.z = v[2];
    if (!batch.add(p)) in.failAtLine("a non-finite coordinate " + detail::describePoint(p));
  }
  batch.flush();
  info.declared_points = info.points;
  if (info.points == 0) in.fail("holds no point");
  return info;
}

}  // namespace arena::pointcloud
