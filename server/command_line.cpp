#include "command_line.h"

#include <iostream>

namespace lucent {

bool answerHelpOrRequire(const CommandFiles& files, bool help, const std::string& input, const std::string& output, const char* usage) {
  if (help) {
    std::cout << usage;
    return true;
  }
  if (input.empty()) throw InputError(files.command, "needs " + files.inputWhat + "\n" + usage);
  if (output.empty()) throw InputError(files.command, "needs -o " + files.outputForms);
  return false;
}

void takeCommonArgument(const std::string& a, std::string& input, bool& help, const char* oneInput) {
  if (a == "-h" || a == "--help")
    help = true;
  else if (!a.empty() && a[0] == '-')
    throw InputError(a, "unknown option");
  else if (input.empty())
    input = a;
  else
    throw InputError(a, std::string("unexpected argument (") + oneInput + ")");
}

void printWarnings(const Warnings& warnings) {
  for (const std::string& line : warnings.lines) std::cerr << "lucent: warning: " << line << "\n";
}

}  // namespace lucent
