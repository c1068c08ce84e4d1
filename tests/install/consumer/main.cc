// Parses a plan with the installed library and prints its goal count.
#include <iostream>

#include "compiler/diagnostic.h"
#include "schema/plan_schema.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  biimaps::DiagnosticList list;
  biimaps::LoadResult result = biimaps::schema::LoadPlan(argv[1], list);
  if (result.io_error || !result.plan || list.HasErrors()) return 1;
  std::cout << result.plan->goals.size() << " goals\n";
  return 0;
}
