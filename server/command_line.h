#pragma once
// What the subcommands of the command line share: their start (--help, the files they
// need) and how they report warnings.
#include <string>
#include <vector>

#include "core/error.h"

namespace lucent {

// The two files a command works on, checked before anything is read.
struct CommandFiles {
  std::string command;      // "render", "bake"
  std::string inputWhat;    // "an input file", "a model file"
  std::string outputForms;  // "OUT", "OUT.glb|OUT.png|OUT.exr"
};

// True when --help was asked for: `usage` is printed and the command ends with 0.
// Otherwise throws InputError naming the command when the input or -o OUT is missing.
bool answerHelpOrRequire(const CommandFiles& files, bool help, const std::string& input, const std::string& output, const char* usage);

// Walks a command's arguments: `for (ArgumentCursor c(args); c.next();)`, then value()
// takes the argument that follows a flag (InputError naming the flag when there is none).
class ArgumentCursor {
 public:
  explicit ArgumentCursor(const std::vector<std::string>& args) : args_(args) {}
  bool next() { return ++at_ < args_.size(); }
  const std::string& argument() const { return args_[at_]; }
  const std::string& value() {
    if (at_ + 1 >= args_.size()) throw InputError(args_[at_], "needs a value");
    return args_[++at_];
  }

 private:
  const std::vector<std::string>& args_;
  size_t at_ = static_cast<size_t>(-1);
};

// What every command does with an argument that is none of its own flags: -h/--help sets
// `help`, an unknown flag is an InputError, the first other argument is the `input` file and
// a second one an error that says `oneInput` ("one model is allowed").
void takeCommonArgument(const std::string& argument, std::string& input, bool& help, const char* oneInput);

// "lucent: warning: ..." on stderr, a line each.
void printWarnings(const Warnings& warnings);

}  // namespace lucent
