// libFuzzer target: the binary plan decoder. A plan that decodes must
// re-encode to the same bytes (the reader only accepts canonical input).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/diagnostic.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  biimaps::DiagnosticList list;
  auto plan = biimaps::ReadBinaryPlan(bytes, "fuzz.bpl", list);
  if (plan && list.HasErrors()) std::abort();    // a plan comes with no error
  if (!plan && !list.HasErrors()) std::abort();  // a refusal always says why
  if (plan) {
    biimaps::BinaryInfo info;
    biimaps::DiagnosticList again;
    biimaps::ReadBinaryPlan(bytes, "fuzz.bpl", again, &info);
    biimaps::BinaryWriteOptions options;
    options.strip_names = !info.has_names;
    if (biimaps::WriteBinaryPlan(*plan, options).bytes != bytes) std::abort();
  }
  return 0;
}
