// Writes a seeded clutter scene file: generate_scene packed|pile <seed> <objects> <output.yaml>
// (how the scenes/clutter_*.yaml library files were made; the generators are in scene_generator.h).
#include "pr2_sim_bullet/scene_generator.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace pr2_sim_bullet;
  if (argc != 5 || (std::string(argv[1]) != "packed" && std::string(argv[1]) != "pile")) {
    std::cerr << "usage: generate_scene packed|pile <seed> <objects 1-20> <output.yaml>\n";
    return 2;
  }
  const int objects = std::atoi(argv[3]);
  if (objects < 1 || objects > 20) {
    std::cerr << "generate_scene: objects must be 1-20\n";
    return 2;
  }
  GeneratorParams params;
  params.objects = objects;
  params.table.centre = Eigen::Vector2d(0.6, 0.0);
  params.region_centre = Eigen::Vector2d(0.6, 0.0);
  const uint32_t seed = static_cast<uint32_t>(std::strtoul(argv[2], nullptr, 10));
  const std::string kind = argv[1];
  SceneDescription scene = kind == "packed" ? generatePacked(seed, params) : generatePile(seed, params);
  // A fresh world settles a saved pile slightly differently from the one that built it: let it come to rest.
  scene.settle_time = 1.0;
  std::ofstream out(argv[4]);
  out << "# Generated: generate_scene " << kind << " " << seed << " " << objects << " (household objects of the "
      << "paper's list,\n# " << scene.objects.size() << " placed).\n"
      << sceneToYaml(scene);
  if (!out) {
    std::cerr << "generate_scene: cannot write " << argv[4] << "\n";
    return 1;
  }
  return 0;
}
