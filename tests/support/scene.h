// Builds models from parts made in code, through the same model builder as scenario files, so
// the closed-form benchmarks exercise the whole pipeline.
#pragma once

#include <atomic>
#include <string>

#include "engine/dynamics/simulation.h"
#include "engine/io/model_builder.h"

namespace quern::testing {

// A scenario with the engine's defaults, no springs, no loads, one contact region "R" once parts
// are given, and a generator returning `parts`.
inline io::BuiltModel buildScene(const PartSet& parts, io::Scenario scenario) {
  static std::atomic<int> counter{0};
  const std::string name = "test_parts_" + std::to_string(counter++);
  io::registerGenerator(name, [parts](const io::GeneratorSettings&) { return parts; });
  io::GeneratorSettings gen;
  gen.name = name;
  scenario.generator = gen;
  if (scenario.file.empty()) scenario.file = "<test scene>";
  if (scenario.name.empty()) scenario.name = name;
  return io::buildModel(scenario);
}

inline Part makePart(const std::string& name, Jaw jaw, const std::string& region, TriMesh mesh) {
  Part p;
  p.name = name;
  p.jaw = jaw;
  p.region = region;
  p.mesh_W = std::move(mesh);
  return p;
}

inline io::LawSettings constantLaw(double value_N) {
  io::LawSettings law;
  law.kind = LoadLaw::Kind::kConstant;
  law.value_N = value_N;
  return law;
}

}  // namespace quern::testing
