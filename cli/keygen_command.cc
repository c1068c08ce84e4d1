// SPDX-License-Identifier: Apache-2.0
// `biimaps keygen -o NAME [--force]`: a new Ed25519 key pair for signing
// binary plans (compiler/plan_signature.h): NAME.key, the secret, written
// atomically with mode 0600 from the start, and NAME.pub, the public key
// vehicles trust. Refuses to replace an existing NAME.key or NAME.pub
// unless --force: a lost secret key cannot be recovered, and plans signed
// with it would stop verifying under a new public key.
// `biimaps keygen --fleet -o NAME`: a new fleet key for keyed status
// frames (compiler/frame_auth.h), NAME.fleet, mode 0600, which every
// vehicle of the fleet holds.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <system_error>

#include "cli/command.h"
#include "cli/output_paths.h"
#include "compiler/atomic_file.h"
#include "compiler/frame_auth.h"
#include "compiler/plan_signature.h"
#include "report/terminal.h"

namespace biimaps::cli {
namespace {

struct KeygenCommandOptions {
  std::string output;  // NAME: writes NAME.key and NAME.pub
  bool force = false;
  bool fleet = false;  // a fleet key, NAME.fleet, instead of a key pair
};

// A path keygen may write: absent (or --force) and a valid output path.
bool MayWriteKey(const std::string& path, bool force, const Io& io) {
  std::error_code ec;
  if (!force && std::filesystem::symlink_status(path, ec).type() !=
                    std::filesystem::file_type::not_found) {
    io.err << "error: '" << report::EscapeControls(path)
           << "' exists; nothing written (--force replaces it)\n";
    return false;
  }
  if (auto problem = OutputPathProblem("-o", path, {})) {
    io.err << "error: " << *problem << '\n';
    return false;
  }
  return true;
}

int RunFleetKeygen(const KeygenCommandOptions& options, const Io& io) {
  const std::string path = options.output + ".fleet";
  if (!MayWriteKey(path, options.force, io)) return kExitUsage;
  const FleetKey key = GenerateFleetKey();
  if (Status written = WriteSecretFileAtomically(path, FormatFleetKeyFile(key));
      !written.ok()) {
    io.err << "error: " << written.message() << '\n';
    return kExitUsage;
  }
  io.out << fmt::format("{}: fleet key {}\n", report::EscapeControls(path),
                        FleetKeyId(key));
  return kExitOk;
}

int RunKeygen(const KeygenCommandOptions& options, const Io& io) {
  if (options.fleet) return RunFleetKeygen(options, io);
  const std::string secret_path = options.output + ".key";
  const std::string public_path = options.output + ".pub";
  for (const std::string& path : {secret_path, public_path}) {
    if (!MayWriteKey(path, options.force, io)) return kExitUsage;
  }
  SecretKey key = GenerateSecretKey();
  // The secret first: a public key without its secret would be useless.
  if (Status error =
          WriteSecretFileAtomically(secret_path, FormatSecretKeyFile(key));
      !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return kExitUsage;
  }
  if (Status error = WriteFileAtomically(public_path,
                                         FormatPublicKeyFile(key.public_key()));
      !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return kExitUsage;
  }
  io.out << fmt::format(
      "{}, {}: Ed25519 key {}\n", report::EscapeControls(secret_path),
      report::EscapeControls(public_path), KeyId(key.public_key()));
  return kExitOk;
}

}  // namespace

RunFn SetupKeygen(CLI::App& sub) {
  auto options = std::make_shared<KeygenCommandOptions>();
  sub.add_option("-o,--output", options->output,
                 "write the secret key to NAME.key (mode 0600) and the "
                 "public key to NAME.pub")
      ->required()
      ->type_name("NAME");
  sub.add_flag("--force", options->force,
               "replace an existing NAME.key or NAME.pub");
  sub.add_flag("--fleet", options->fleet,
               "write a fleet key for keyed status frames to NAME.fleet "
               "(mode 0600) instead of a key pair");
  return [options](const Io& io) { return RunKeygen(*options, io); };
}

}  // namespace biimaps::cli
