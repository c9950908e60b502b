#include "cobeam/fem/fem_files.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam::fem {
namespace fs = std::filesystem;
namespace {

std::vector<double> numbers(const std::string& line) {
  std::vector<double> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    if (cell.find_first_not_of(" \t\r") == std::string::npos) continue;
    out.push_back(std::stod(cell));
  }
  return out;
}

std::ifstream open(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw UserError(fmt::format("cannot read '{}'", path.string()));
  return in;
}

}  // namespace

Mesh read_mesh(const fs::path& inp) {
  std::ifstream in = open(inp);
  Mesh mesh;
  std::unordered_map<long, std::size_t> element_index;
  enum class Block { none, nodes, elements, phase } block = Block::none;
  int phase = -1;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    try {
      if (line.rfind("**", 0) == 0) continue;
      if (line.rfind("*", 0) == 0) {
        block = Block::none;
        if (line.rfind("*NODE", 0) == 0) block = Block::nodes;
        if (line.rfind("*ELEMENT", 0) == 0 && (line.find("C3D10") != std::string::npos || line.find("C3D4") != std::string::npos))
          block = Block::elements;
        if (const auto at = line.find("ELSET=PHASE"); line.rfind("*ELSET", 0) == 0 && at != std::string::npos) {
          block = Block::phase;
          phase = std::stoi(line.substr(at + 11));
        }
        continue;
      }
      if (block == Block::none) continue;  // the heading, and the blocks cobeam does not read
      const std::vector<double> v = numbers(line);
      if (v.empty()) continue;
      if (block == Block::nodes) {
        if (v.size() < 4) throw UserError("a node needs an id and three coordinates");
        mesh.node_index[static_cast<long>(v[0])] = mesh.node_id.size();
        mesh.node_id.push_back(static_cast<long>(v[0]));
        mesh.node_position.emplace_back(v[1], v[2], v[3]);
      } else if (block == Block::elements) {
        if (v.size() != 5 && v.size() != 11) throw UserError("a tetrahedron needs an id and 4 or 10 nodes");
        Mesh::Element e;
        e.id = static_cast<long>(v[0]);
        e.node_count = static_cast<int>(v.size()) - 1;
        for (int k = 0; k < e.node_count; ++k) e.nodes[k] = static_cast<long>(v[1 + k]);
        element_index[e.id] = mesh.elements.size();
        mesh.elements.push_back(e);
      } else if (block == Block::phase) {
        for (double id : v) {
          const auto it = element_index.find(static_cast<long>(id));
          if (it != element_index.end()) mesh.elements[it->second].phase = phase;
        }
      }
    } catch (const std::exception& e) {
      throw UserError(fmt::format("{}:{}: {}", inp.string(), number, e.what()));
    }
  }
  if (mesh.elements.empty()) throw UserError(fmt::format("{}: no tetrahedra", inp.string()));
  return mesh;
}

Results read_results(const fs::path& dat) {
  std::ifstream in = open(dat);
  Results r;
  std::unordered_map<long, int> points;
  enum class Block { none, displacement, stress, volume } block = Block::none;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.find("displacements (vx,vy,vz)") != std::string::npos) { block = Block::displacement; continue; }
    if (line.find("stresses (elem, integ.pnt.") != std::string::npos) { block = Block::stress; continue; }
    if (line.find("volume (element, volume)") != std::string::npos) { block = Block::volume; continue; }
    std::istringstream row(line);
    long id = 0;
    if (!(row >> id)) continue;
    if (block == Block::displacement) {
      Vec3 u;
      if (!(row >> u.x() >> u.y() >> u.z())) throw UserError(fmt::format("{}:{}: a displacement row needs 3 values", dat.string(), number));
      r.displacement[id] = u;
    } else if (block == Block::stress) {
      int point = 0;
      double xx, yy, zz, xy, xz, yz;
      if (!(row >> point >> xx >> yy >> zz >> xy >> xz >> yz))
        throw UserError(fmt::format("{}:{}: a stress row needs a point and 6 values", dat.string(), number));
      Mat3 s;
      s << xx, xy, xz, xy, yy, yz, xz, yz, zz;
      auto [it, fresh] = r.stress.try_emplace(id, Mat3::Zero());
      it->second += s;
      ++points[id];
    } else if (block == Block::volume) {
      double v = 0;
      if (!(row >> v)) throw UserError(fmt::format("{}:{}: a volume row needs a value", dat.string(), number));
      r.volume[id] = v;
    }
  }
  for (auto& [id, s] : r.stress) s /= points[id];
  if (r.displacement.empty()) throw UserError(fmt::format("{}: no displacements (did CalculiX finish?)", dat.string()));
  return r;
}

}  // namespace cobeam::fem
