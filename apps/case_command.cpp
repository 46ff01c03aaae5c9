#include <filesystem>
#include <iostream>

#include "algorithms/cases.h"
#include "apps/command_line.h"
#include "apps/commands.h"
#include "apps/staged_output.h"
#include "apps/write_field.h"
#include "apps/write_surface.h"
#include "apps/write_voronoi.h"
#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf::app {
namespace {

constexpr const char* case_usage =
    "usage: cdfmesh case NAME --out DIR\n"
    "       cdfmesh case --list\n"
    "Runs a built-in case with the thesis's parameters and writes its outputs into DIR.";

int run_surface_case(const std::string& name, const std::string& dir) {
  SurfaceCase c = surface_case(name);
  Progress progress(c.name);
  c.job.progress = [&](std::size_t n) { progress(n); };
  const SurfaceMesh result = mesh_surface(c.surface, c.job);
  progress.finish(result.field.tree().leaf_count());
  write_surface(result, dir, c.window);
  if (c.image) write_png(*c.image, (std::filesystem::path(dir) / "input.png").string());
  if (c.poly) {
    StagedOutput staged;
    write_poly(*c.poly, staged.open((std::filesystem::path(dir) / "input.poly").string()));
    staged.commit();
  }
  std::cout << c.name << ": " << result.points->size() << " surface points, "
            << result.mesh.nodes.size() << " nodes, " << result.mesh.polygon_count()
            << " polygons -> " << dir << "\n";
  return 0;
}

int run_voronoi_case(const std::string& name, const std::filesystem::path& dir) {
  VoronoiCase c = voronoi_case(name);
  Progress progress(c.name);
  c.job.progress = [&](std::size_t n) { progress(n); };
  const VoronoiMesh mesh = mesh_voronoi(c.input.sites, c.job);
  progress.finish(mesh.tree.leaf_count());
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create: " + ec.message());
  write_voronoi(mesh, c.input,
                {(dir / "edges.csv").string(), (dir / "figure.svg").string(),
                 (dir / "mesh.vtu").string(), (dir / "stats.json").string(), true, c.window});
  StagedOutput staged;
  std::ostream& sites = staged.open((dir / "sites.csv").string());
  sites << "x,y\n";
  for (const Vec<2>& s : c.input.sites)
    sites << real_text(s.x()) << ',' << real_text(s.y()) << '\n';
  write_poly(c.poly, staged.open((dir / "input.poly").string()));
  staged.commit();
  std::cout << c.name << ": " << voronoi_summary(mesh) << " -> " << dir.string() << "\n";
  return 0;
}

int run_offset_case(const std::string& name, const std::filesystem::path& dir) {
  OffsetCase c = offset_case(name);
  Progress progress(c.name);
  c.job.progress = [&](std::size_t n) { progress(n); };
  const OffsetSurfaces result = offset_surfaces(c.points, c.job);
  progress.finish(result.field.tree().leaf_count());
  write_surface(result, dir.string());
  StagedOutput staged;
  if (c.mesh) {
    write_obj(*c.mesh, staged.open((dir / "input.obj").string()));
  } else {
    std::ostream& points = staged.open((dir / "input.csv").string());
    points << "x,y,z\n";
    for (const Vec<3>& x : c.points.coords())
      points << real_text(x[0]) << ',' << real_text(x[1]) << ',' << real_text(x[2]) << '\n';
  }
  staged.commit();
  std::cout << c.name << ": " << result.points->size() << " surface points, "
            << result.field.tree().leaf_count() << " leaves, " << result.nodes.size()
            << " nodes -> " << dir.string() << "\n";
  return 0;
}

}  // namespace

int run_case(const std::vector<std::string>& args) {
  po::options_description o("case options");
  o.add_options()("name", po::value<std::string>(), "the case")("list", "list the cases")(
      "out", po::value<std::string>(), "output directory (created if missing)");
  po::positional_options_description positional;
  positional.add("name", 1);
  po::variables_map vm;
  po::options_description all = o;
  all.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  } catch (const po::error& e) {
    throw InputError(e.what());
  }
  if (vm.count("help")) {
    std::cout << case_usage << "\n\n" << all << "\n";
    return 0;
  }
  if (vm.count("list")) {
    for (const auto& [name, description] : list_cases())
      std::cout << name << "\t" << description << "\n";
    return 0;
  }
  if (!vm.count("name")) throw InputError("case: name a case (cdfmesh case --list shows them)");
  if (!vm.count("out")) throw InputError("case: --out DIR is required");
  if (is_voronoi_case(vm["name"].as<std::string>()))
    return run_voronoi_case(vm["name"].as<std::string>(), vm["out"].as<std::string>());
  if (is_offset_case(vm["name"].as<std::string>()))
    return run_offset_case(vm["name"].as<std::string>(), vm["out"].as<std::string>());
  if (is_surface_case(vm["name"].as<std::string>()))
    return run_surface_case(vm["name"].as<std::string>(), vm["out"].as<std::string>());
  FieldCase c = field_case(vm["name"].as<std::string>());
  const std::filesystem::path dir = vm["out"].as<std::string>();
  Progress progress(c.name);
  c.job.options.progress = [&](std::size_t n) { progress(n); };
  const Field<2> field = build_field(c.points, c.job);
  progress.finish(field.tree().leaf_count());
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create: " + ec.message());
  FieldOutputs out;
  out.leaves = (dir / "leaves.csv").string();
  out.vtu = (dir / "field.vtu").string();
  out.svg = (dir / "field.svg").string();
  write_field(field, out);
  std::cout << c.name << ": " << c.points.size() << " points, " << field.tree().leaf_count()
            << " leaves -> " << dir.string() << "/{leaves.csv,field.vtu,field.svg}\n";
  return 0;
}

}  // namespace cdf::app
