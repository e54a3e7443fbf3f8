#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "tools/generators/goat_jaw.h"
#include "tools/generators/goat_jaw_recipe.h"
#include "tools/quern/commands.h"

namespace quern::cli {

int generateCommand(const GenerateOptions& options) {
  namespace fs = std::filesystem;
  if (options.generator != "goat_jaw") throw InputError("", "generator", -1, "unknown generator '" + options.generator + "' (known: goat_jaw)");
  const std::string recipe_path = options.recipe.empty()
                                      ? (fs::path(QUERN_SOURCE_DIR) / "assets" / "goat" / "goat_jaw.yaml").string()
                                      : options.recipe;
  generators::GoatJawRecipe recipe = generators::readGoatJawRecipe(recipe_path);
  if (options.edge_mm > 0) recipe.edge_m = options.edge_mm * 1e-3;
  const PartSet set = generators::generateGoatJaw(recipe);
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) throw InputError(options.out_dir, "--out", -1, "cannot create the folder: " + ec.message());
  for (const Part& p : set.parts) {
    const std::string file = (fs::path(options.out_dir) / (p.name + "." + options.format)).string();
    io::saveMesh(file, p.mesh_W, 1e-3);
    std::printf("%s  %zu nodes, %zu triangles (mm)\n", file.c_str(), p.mesh_W.vertexCount(), p.mesh_W.triangleCount());
  }
  for (const Landmark& l : set.landmarks)
    std::printf("landmark %-24s (%8.2f, %8.2f, %8.2f) mm\n", l.name.c_str(), l.p_W.x() * 1e3, l.p_W.y() * 1e3, l.p_W.z() * 1e3);
  return 0;
}

}  // namespace quern::cli
