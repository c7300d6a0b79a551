#include "inundate/tools/open_boundaries.hpp"
#include "inundate/tools/solver_setup.hpp"

#include <cstdio>
#include <stdexcept>

namespace inundate::tools {
namespace {

namespace sc = scenarios;
namespace fo = sim::forcing;

std::string g4(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

template <class F>
void visit(const std::vector<sc::SceneNode>& nodes, F&& f) {
  for (const sc::SceneNode& n : nodes) {
    f(n);
    visit(n.children, f);
  }
}

std::string label(const sc::SceneNode& n) {
  return std::string(n.type == sc::NodeType::Inflow ? "inflow" : "outflow") +
         (n.name.empty() ? "" : " '" + n.name + "'") + " (line " + std::to_string(n.source_line) + ") on " +
         n.open_boundary.face;
}

}  // namespace

std::vector<std::string> open_boundary_files(const sc::Scenario& s) {
  std::vector<std::string> files;
  visit(s.scene, [&](const sc::SceneNode& n) {
    if (n.type == sc::NodeType::Inflow && !n.open_boundary.file.empty())
      files.push_back(sc::resolve_path(s, n.open_boundary.file));
  });
  return files;
}

fo::OpenBoundaries make_open_boundaries(const sc::Scenario& s, const geometry::SeedResult& seed,
                                        const std::function<void(const std::string&)>& info) {
  const sc::SceneNode* domain = nullptr;
  std::vector<const sc::SceneNode*> nodes;
  visit(s.scene, [&](const sc::SceneNode& n) {
    if (n.type == sc::NodeType::Domain) domain = &n;
    if (n.type == sc::NodeType::Inflow || n.type == sc::NodeType::Outflow) nodes.push_back(&n);
  });
  if (nodes.empty()) return {};
  const double support_layers = geometry::solid_layers(s.solver.h_over_dx);
  std::vector<fo::OpenFace> faces;
  std::vector<std::string> lines;
  for (const sc::SceneNode* n : nodes) {
    const sc::OpenBoundaryNode& o = n->open_boundary;
    const std::string name = label(*n);
    if (!domain)
      throw std::runtime_error(s.source_file + ":" + std::to_string(n->source_line) + ": " + name +
                               ": an open boundary lies on a face of the domain; expected a domain node in the scene");
    for (const std::string& wall : domain->domain.walls)
      if (wall == o.face)
        throw std::runtime_error(s.source_file + ":" + std::to_string(n->source_line) + ": " + name +
                                 ": the domain (line " + std::to_string(domain->source_line) + ") has a wall on " +
                                 o.face + "; expected its walls without " + o.face);
    fo::OpenFace f;
    f.name = name;
    f.flow = n->type == sc::NodeType::Inflow ? fo::OpenFlow::Inflow : fo::OpenFlow::Outflow;
    f.axis = o.face[0] == 'x' ? 0 : 1;
    const bool min_face = o.face.substr(1) == "min";
    f.inward = min_face ? 1.0 : -1.0;
    f.domain_min = {domain->domain.min[0], domain->domain.min[1], domain->domain.min[2]};
    f.domain_max = {domain->domain.max[0], domain->domain.max[1], domain->domain.max[2]};
    f.face = min_face ? f.domain_min[f.axis] : f.domain_max[f.axis];
    f.width = o.width > 0.0 ? o.width : (support_layers + 1.0) * s.dx;
    std::string line = name + ": buffer " + g4(f.width) + " m";
    if (f.flow == fo::OpenFlow::Inflow) {
      if (!o.file.empty()) {
        const std::string file = sc::resolve_path(s, o.file);
        f.inflow = fo::read_inflow_csv(file);
        line += ", level and velocity from " + file + " (" + std::to_string(f.inflow.time.size()) + " rows, " +
                g4(f.inflow.time.front()) + " to " + g4(f.inflow.time.back()) + " s)";
      } else {
        f.inflow = fo::constant_inflow(*o.level, o.velocity, o.tangential_velocity);
        line += ", level " + g4(*o.level) + " m, velocity " + g4(o.velocity) + " m/s into the domain";
      }
    } else {
      f.level = o.level;
      line += o.level ? ", pressure hydrostatic under the level " + g4(*o.level) + " m"
                      : ", pressure hydrostatic under the buffer's own level";
    }
    faces.push_back(std::move(f));
    lines.push_back(line);
  }
  try {
    fo::OpenBoundaries open(std::move(faces), seed.particles, s.dx, s.dimension,
                            {s.gravity[0], s.gravity[1], s.gravity[2]}, s.fluid.density, free_surface_pressure(s));
    for (std::size_t k = 0; k < open.size(); ++k)
      if (info) info(lines[k] + "; " + std::to_string(open.open_cells(k)) + " open lattice cells across the face");
    return open;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(s.source_file + ": " + e.what());
  }
}

}  // namespace inundate::tools
