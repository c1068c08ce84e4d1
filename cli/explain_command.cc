// SPDX-License-Identifier: Apache-2.0
// `biimaps explain CODE`: one diagnostic code in full, with a bad and a
// good example.
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>
#include <string>

#include "cli/command.h"
#include "report/rule_docs.h"

namespace biimaps::cli {

RunFn SetupExplain(CLI::App& sub) {
  auto code_text = std::make_shared<std::string>();
  sub.add_option("code", *code_text,
                 "the code (BIM101) or its name (duplicate-goal-name)")
      ->required()
      ->type_name("CODE");
  return [code_text](const Io& io) {
    std::optional<Code> code = ParseCode(*code_text);
    if (!code) {
      io.err << "error: unknown diagnostic code '" << *code_text
             << "' (`biimaps rules` lists them)";
      if (std::string hint = report::CodeSuggestion(*code_text);
          !hint.empty()) {
        io.err << "; " << hint;
      }
      io.err << '\n';
      return kExitUsage;
    }
    report::WriteExplanation(RuleOf(*code), io.out);
    return kExitOk;
  };
}

}  // namespace biimaps::cli
