// SPDX-License-Identifier: Apache-2.0
// `biimaps inspect IN.bpl [--frames] [--verify NAME.pub]...`: what a
// binary plan holds -- its header, its sections with offsets and sizes, its
// fingerprint, its signature (checked against the --verify keys) -- and,
// with --frames, the status-frame layout for its plan bit by bit, in the
// manner of `dccl --analyze`. A binary whose body does not check out still
// shows its header and sections, then its BIM6xx diagnostic (exit 1).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "cli/binary_plan_io.h"
#include "cli/command.h"
#include "compiler/binary_format.h"
#include "compiler/fingerprint.h"
#include "compiler/status_frame.h"
#include "report/terminal.h"

namespace biimaps::cli {
namespace {

struct InspectCommandOptions {
  std::string file;
  bool frames = false;
  std::vector<std::string> verify;  // trusted public key files
};

// "name.......bits": dots fill the line to a fixed width, as dccl does.
std::string Dotted(std::string_view name, uint64_t bits, size_t width = 44) {
  std::string value = fmt::format("{}", bits);
  size_t dots = width > name.size() + value.size()
                    ? width - name.size() - value.size()
                    : 1;
  return fmt::format("{}{}{}", name, std::string(dots, '.'), value);
}

void PrintHeader(const BinaryFile& file, const std::string& path,
                 std::ostream& out) {
  const BinaryInfo& info = *file.info;
  out << fmt::format("binary plan {}\n", path);
  out << fmt::format("  version      {}\n", info.version);
  out << fmt::format("  size         {} bytes\n", info.length);
  out << fmt::format("  names        {}\n",
                     info.has_names ? "present" : "stripped");
  out << fmt::format("  fingerprint  {} (frames carry 0x{:04x})\n",
                     FingerprintHex(info.fingerprint),
                     ShortFingerprint(info.fingerprint));
  out << fmt::format("  checksum     0x{:08x} (CRC-32, matches)\n",
                     info.checksum);
  out << "sections\n";
  out << "    offset      size  section\n";
  auto row = [&](uint64_t offset, uint64_t size, std::string_view name) {
    out << fmt::format("  {:>8}  {:>8}  {}\n", offset, size, name);
  };
  row(0, bpl::kFixedHeaderSize, "header");
  row(bpl::kFixedHeaderSize, info.header_size - bpl::kFixedHeaderSize,
      "section table");
  for (const BinarySection& s : info.sections)
    row(s.offset, s.size, bpl::TagName(s.tag));
  row(info.length - bpl::kChecksumSize, bpl::kChecksumSize, "checksum");
  if (file.bytes.size() > info.length &&
      UnsignedPart(file.bytes).size() == info.length) {
    row(info.length, file.bytes.size() - info.length, "signature");
  }
}

void PrintSignature(const BinaryFile& file, size_t trusted, std::ostream& out) {
  if (!file.signature) {
    if (trusted > 0) out << "signature    none\n";
    return;
  }
  out << fmt::format(
      "signature    Ed25519 by key {}, {}\n", file.signature->key_id,
      file.signature->verified ? fmt::format("verified ({} trusted key{})",
                                             trusted, trusted == 1 ? "" : "s")
                               : std::string("not verified (no --verify key)"));
}

void PrintPlan(const Plan& plan, std::ostream& out) {
  size_t template_goals = plan.goals.size() - plan.static_goal_count;
  out << fmt::format("plan '{}', format {}, id-bits {}\n",
                     report::EscapeControls(plan.name), plan.format,
                     plan.id_bits);
  out << fmt::format(
      "  goals        {} static (ids below {}), {} in the target template\n",
      plan.static_goal_count, plan.static_id_end, template_goals);
  if (uint64_t ids = TargetIdCount(plan); ids > 0) {
    out << fmt::format(
        "  target ids   {}..{} ({} vehicles x {} targets x {} goal{})\n",
        plan.static_id_end, plan.static_id_end + ids - 1, plan.fleet.size(),
        plan.targets->max_per_vehicle, plan.targets->goal_count,
        plan.targets->goal_count == 1 ? "" : "s");
  }
  out << fmt::format("  definitions  {}, world variables {}, vehicles {}\n",
                     plan.definitions.size(), plan.variables.size(),
                     plan.fleet.size());
}

void PrintFrames(const Plan& plan, const FrameLayout& layout,
                 std::ostream& out) {
  uint32_t worst = layout.WorstCaseBits();
  uint32_t header = layout.header_bits_max();
  out << fmt::format("\n= status frame for '{}' =\n",
                     report::EscapeControls(plan.name));
  out << fmt::format("Actual maximum size of frame: {} bytes / {} bits\n",
                     layout.WorstCaseBytes(), worst);
  out << "        " << Dotted("header", header) << '\n';
  out << "        " << Dotted("entries", worst - header) << '\n';
  out << "        "
      << Dotted("padding to full byte", layout.WorstCaseBytes() * 8 - worst)
      << '\n';
  out << fmt::format("Allowed maximum size of frame: {} bytes / {} bits\n",
                     kMaxFrameBytes, kMaxFrameBits);
  out << "------------------------------ Fields "
         "------------------------------\n";
  int n = 0;
  for (const FrameField& f : layout.Fields()) {
    out << fmt::format("{:>4}. {}  x {:<6} {}\n", ++n,
                       Dotted(report::EscapeControls(f.name), f.bits, 34),
                       f.occurs, report::EscapeControls(f.meaning));
  }
  out << fmt::format(
      "one frame carries up to {} completions or {} targets (any mix within {} "
      "bits); "
      "at least {} entries of either kind\n",
      layout.max_completed(), layout.max_targets(), layout.item_budget_bits(),
      layout.min_items_per_frame());
}

int RunInspect(const InspectCommandOptions& options, const Io& io) {
  std::optional<std::vector<PublicKey>> trusted =
      ReadPublicKeyFiles(options.verify, io);
  if (!trusted) return kExitUsage;
  std::optional<BinaryFile> file = ReadBinaryFile(options.file, io, *trusted);
  if (!file) return kExitUsage;
  if (file->info) PrintHeader(*file, options.file, io.out);
  if (!file->plan) {
    PrintFileDiagnostics(options.file, std::move(file->diagnostics), io);
    return kExitFindings;
  }
  PrintSignature(*file, trusted->size(), io.out);
  PrintPlan(*file->plan, io.out);
  if (!options.frames) return kExitOk;
  StatusOr<FrameLayout> layout = FrameLayout::ForPlan(*file->plan);
  if (!layout.ok()) {
    io.err << "error: no status frame layout for this plan: "
           << layout.status().message() << '\n';
    return kExitFindings;
  }
  PrintFrames(*file->plan, *layout, io.out);
  return kExitOk;
}

}  // namespace

RunFn SetupInspect(CLI::App& sub) {
  auto options = std::make_shared<InspectCommandOptions>();
  sub.add_option("binary", options->file, "binary plan (.bpl) to describe")
      ->required()
      ->type_name("IN.bpl");
  sub.add_flag("--frames", options->frames,
               "also print the status-frame layout for this plan, bit by bit, "
               "and the worst-case frame size");
  sub.add_option("--verify", options->verify,
                 "require a signature by this Ed25519 public key (from "
                 "`biimaps keygen`; repeat for several trusted keys): an "
                 "unsigned or wrongly signed binary is refused")
      ->type_name("NAME.pub")
      ->allow_extra_args(false);
  return [options](const Io& io) { return RunInspect(*options, io); };
}

}  // namespace biimaps::cli
