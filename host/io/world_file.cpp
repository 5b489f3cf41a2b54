#include "io/world_file.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace esoc {

void write_world(const std::string& path, const sim::World& w) {
  write_atomically(path, [&](std::ostream& out) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "room %.17g %.17g %.17g\n", w.room.x(), w.room.y(), w.room.z());
    out << "# esoc-lam simulated world: metres, axis-aligned boxes\n" << buf;
    for (const auto& b : w.boxes) {
      std::snprintf(buf, sizeof(buf), "box %.17g %.17g %.17g %.17g %.17g %.17g\n", b.min.x(), b.min.y(), b.min.z(),
                    b.max.x(), b.max.y(), b.max.z());
      out << buf;
    }
  });
}

sim::World read_world(const std::string& path) {
  std::istringstream in(read_file(path));
  sim::World w;
  bool have_room = false;
  std::size_t line_no = 0;
  for (std::string line; read_line(in, line, path, line_no + 1);) {
    ++line_no;
    auto tokens = split_whitespace(line);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    const std::string kind = tokens[0];
    const std::size_t wanted = kind == "room" ? 3 : kind == "box" ? 6 : 0;
    auto bad = [&](const std::string& what) { return std::runtime_error(path + ":" + std::to_string(line_no) + ": " + what); };
    if (!wanted) throw bad("expected 'room X Y Z' or 'box x0 y0 z0 x1 y1 z1', found '" + kind + "'");
    if (tokens.size() != wanted + 1)
      throw bad(kind + ": expected " + std::to_string(wanted) + " numbers, found " + std::to_string(tokens.size() - 1));
    double v[6];
    for (std::size_t i = 0; i < wanted; ++i)
      if (!parse_number(tokens[i + 1], &v[i]) || !std::isfinite(v[i]))
        throw bad(kind + ": field " + std::to_string(i + 1) + ": '" + tokens[i + 1] + "' is not a finite number");
    if (kind == "room") {
      if (v[0] <= 0 || v[1] <= 0 || v[2] <= 0) throw bad("room: dimensions must be positive");
      w.room = Eigen::Vector3d(v[0], v[1], v[2]);
      have_room = true;
    } else {
      const Eigen::Vector3d lo(v[0], v[1], v[2]), hi(v[3], v[4], v[5]);
      if ((hi - lo).minCoeff() < 0) throw bad("box: the second corner must not be below the first");
      w.boxes.push_back({lo, hi});
    }
  }
  if (!have_room) throw std::runtime_error(path + ": no 'room' line");
  return w;
}

}  // namespace esoc
