// `rstation import` and `rstation export` (see exchange_command.hpp).
#include "app/exchange_command.hpp"

#include "app/atomic_file.hpp"
#include "app/scene_loading.hpp"
#include "engine/exchange/cad_import.hpp"
#include "engine/exchange/mesh_conversion.hpp"
#include "engine/exchange/mjcf_export.hpp"
#include "engine/exchange/urdf_export.hpp"
#include "engine/exchange/urdf_import.hpp"

#include <filesystem>
#include <ostream>

namespace rs::app {

namespace {

/// A mesh file as binary STL for MuJoCo: a CAD file (STEP, IGES) tessellated at its default
/// deflection (rstation_cad), any other through assimp (convertMeshToStl). "" when written, else why not.
std::string meshToStl(const std::string& source, const std::string& target) {
  if (!isCadFile(source)) return convertMeshToStl(source, target);
  try {
    const std::shared_ptr<const CadPart> part = importCadCached(source);
    std::vector<const CadMesh*> all;
    for (const CadSolid& s : part->solids) all.push_back(&s.mesh);
    const std::filesystem::path out(target);
    if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
    writeFileAtomically(target, binaryStl(all, "rstation export of " + out.filename().string() + ", metres"));
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace

int runImport(const ImportCommandOptions& options, std::ostream& out, std::ostream& err) {
  return runReportingErrors(err, [&] {
    UrdfImportOptions o;
    o.search_path = options.package_paths;
    o.missing_mesh_is_warning = options.allow_missing_meshes;
    o.unphysical_inertia_is_warning = options.accept_unphysical_inertia;
    o.flange = options.flange;
    UrdfImportNotes notes;
    const Scene scene = importUrdf(options.urdf, o, &notes);
    printWarnings(scene.warnings, err);
    saveScene(scene, options.output);  // temporary file, renamed into place
    const Scene back = loadScene(options.output);  // what was written loads
    int movable = 0;
    for (const Joint& j : back.top.joints) movable += j.type != JointType::Fixed;
    out << "imported '" << back.top.name << "': " << back.top.links.size() << " links, " << back.top.joints.size()
        << " joints (" << movable << " movable), ground '" << back.ground << "' -> " << options.output << "\n";
    if (!notes.flange.empty()) out << "flange: '" << notes.flange << "', " << notes.flange_reason << " (--flange LINK chooses another)\n";
    int visuals = 0, collisions = 0;
    for (const Link& l : back.top.links) visuals += int(l.visuals.size()), collisions += int(l.collisions.size());
    out << visuals << " visual shape(s), " << collisions << " collision shape(s) besides them\n";
    if (!back.top.meshes.empty())
      out << back.top.meshes.size() << " mimic joint(s) coupled by belts (their gear loops act at the low level, the module's level)\n";
    return kDone;
  }, kAnalysisFailed);
}

int runExport(const ExportCommandOptions& options, std::ostream& out, std::ostream& err) {
  return runReportingErrors(err, [&] {
    if (options.format != "urdf" && options.format != "mjcf")
      throw UsageError("--format must be urdf or mjcf, got '" + options.format + "'");
    const auto level = parseLevel(options.level);
    if (!level) throw UsageError("--level: unknown level '" + options.level + "' (kinematic, high, intermediate or low)");
    const LoadedScene first = loadCompiled(options.scene, {});
    LevelOverrides levels = uniformLevel(first.graph, *level);
    for (const auto& [path, l] : parseLevelSets(options.sets)) levels[path] = l;
    const LoadedScene s = loadCompiled(options.scene, levels);
    printWarnings(s.scene.warnings, err);
    ExportOptions o;
    o.name = s.scene.top.name;
    for (size_t i = 0; i < s.scene.top.gateways.size() && i < s.graph.modules[0].gateways.size(); ++i)
      o.frames.emplace_back(s.scene.top.gateways[i].name, s.graph.modules[0].gateways[i]);
    o.output_dir = std::filesystem::absolute(options.output).parent_path().string();
    o.converted_mesh_dir = std::filesystem::path(options.output).stem().string() + "_meshes";
    o.convert_mesh = meshToStl;
    ExportReport report;
    const std::string text = options.format == "urdf" ? exportUrdf(s.model, s.graph, o, report)
                                                      : exportMjcf(s.model, s.graph, o, report);
    writeFileAtomically(options.output, text);
    out << "exported '" << o.name << "' at the " << options.level << " level to " << options.output << ": "
        << s.model.nlinks - 1 << " bodies, " << s.model.nq << " joints\n";
    if (!report.merged_links.empty()) {
      out << "fixed links merged into the body they are welded to (" << report.merged_links.size() << "):";
      for (const std::string& l : report.merged_links) out << " " << l;
      out << "\n";
    }
    if (!report.converted_meshes.empty()) {
      out << "mesh files converted to binary STL for MuJoCo, which reads binary STL, OBJ and MSH (" << report.converted_meshes.size() << "):\n";
      for (const std::string& m : report.converted_meshes) out << "  - " << m << "\n";
    }
    if (report.cannot_hold.empty()) {
      out << options.format << " holds everything exported\n";
    } else {
      out << "not held by " << (options.format == "urdf" ? "URDF" : "MJCF") << " (" << report.cannot_hold.size() << "):\n";
      for (const std::string& s : report.cannot_hold) out << "  - " << s << "\n";
    }
    return kDone;
  }, kAnalysisFailed);
}

}  // namespace rs::app
