// lucent: the command line. Exit status (interfaces.md): 0 success, 2 bad usage or invalid
// input (with a message naming the field or file), 1 any other failure.
#include <iostream>
#include <string>
#include <vector>

#include "cli/bake_command.h"
#include "cli/fit_command.h"
#include "cli/render_command.h"
#include "cli/serve_command.h"
#include "core/error.h"
#include "gpu/process_settings.h"

namespace {

const char* kUsage =
    "lucent: fast, cheap subsurface-scattering renders of glTF models (CPU Vulkan)\n"
    "usage: lucent <command> [options]\n"
    "  render SCENE.json|MODEL.glb -o OUT   render an image\n"
    "  validate SCENE.json                  check a scene and its model\n"
    "  demo [-o OUT.png]                    render the built-in demo\n"
    "  bake MODEL -o OUT.glb|.png|.exr      bake the local thickness of its materials\n"
    "  serve [--port N ...]                 the HTTP render service\n"
    "  fit MANIFEST.json [-o RESULT.json]   fit translucency to reference renders\n"
    "  --help, --version\n"
    "Run 'lucent <command> --help' for a command's options.\n";

int run(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "lucent " << LUCENT_VERSION << "\n";
    return 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "render") return lucent::renderCommand(rest);
  if (args[0] == "validate") return lucent::validateCommand(rest);
  if (args[0] == "demo") return lucent::demoCommand(rest);
  if (args[0] == "bake") return lucent::bakeCommand(rest);
  if (args[0] == "serve") return lucent::serveCommand(rest);
  if (args[0] == "fit") return lucent::fitCommand(rest);
  std::cerr << "lucent: unknown command '" << args[0] << "'\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  lucent::keepFreedFrameMemory();
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const lucent::InputError& e) {
    for (const lucent::Problem& p : e.problems())
      std::cerr << "lucent: error: " << (p.pointer.empty() ? "" : p.pointer + ": ") << p.message << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lucent: failure: " << e.what() << "\n";
    return 1;
  }
}
