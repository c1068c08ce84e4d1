// SPDX-License-Identifier: Apache-2.0
// The biimaps language server (docs/editors.md): LSP 3.17 over a pair of
// streams, one JSON-RPC message per Content-Length frame.
//
// Threads: a reader turns frames into a queue (and notes $/cancelRequest at
// once, so a request still queued when its cancellation arrives is
// answered with RequestCancelled instead of being run, and one running
// sees its token cancelled, lsp/cancel.h, and ends with the same answer
// at its next check); the caller's
// thread handles the queue in order and is the only one that writes; a
// worker runs the deep check (BIM305) on the newest linted version of a
// document once edits have paused for deep_delay, and hands the findings
// back through the queue, where they are dropped if the document changed
// meanwhile; a check still running when a newer version of its document
// is analysed (or the document closes, or the server exits) is stopped at
// its next state (executor::ExploreOptions::stop). Diagnostics of the front end
// and the linter are published as soon as no further message is waiting, so a
// burst of edits is analysed once.
#ifndef BIIMAPS_LSP_SERVER_H_
#define BIIMAPS_LSP_SERVER_H_

#include <atomic>
#include <chrono>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include "lsp/cancel.h"
#include "lsp/json_rpc.h"

namespace biimaps::lsp {

struct ServerOptions {
  // How long edits must pause before the deep check starts.
  std::chrono::milliseconds deep_delay{400};
  bool deep_check = true;
  // Skip the schema pass after an edit inside one attribute value that
  // lsp/schema_shortcut.h proves valid; off: validate every version (what
  // benchmarks compare against).
  bool schema_shortcut = true;
  // Carry the outline and the name index of the last version over to the
  // next when lsp/incremental.h can, and share the document's line map;
  // off: analyse every version from scratch (what benchmarks compare
  // against).
  bool incremental = true;
  // Apply the nearest biimaps.toml above each plan (lsp/project_config.h);
  // off: the defaults for every plan (--no-config).
  bool project_config = true;
  // The page codeDescription.href links, with "#bim101-duplicate-goal-name"
  // appended: docs/diagnostics.md, wherever it is served; empty: where
  // RuleDocsUri says (compiler/rule_help.h, the installed docs).
  std::string diagnostics_doc_url;
  // Called on the serving thread as each request starts to run, with its
  // id and cancellation token; empty in use. A seam for the tests, which
  // need a request to be running when its $/cancelRequest arrives.
  std::function<void(const Json& id, const CancelToken& cancel)>
      on_request_start;
  // Called on the worker's thread as a deep check starts, with its
  // document and stop flag, and as it ends, with whether it was stopped
  // (a newer version of the document or its close stops it; a stopped
  // check's findings are dropped). Empty in use; seams for the tests.
  std::function<void(const std::string& uri, const std::atomic<bool>& stop)>
      on_deep_start;
  std::function<void(const std::string& uri, bool stopped)> on_deep_end;
};

class ServerState;

class Server {
 public:
  Server(std::ostream& out, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Serves until "exit" or the end of `in` (a client that disconnects),
  // or a frame that cannot be read. Returns the process exit code the
  // protocol asks for: 0 after shutdown then exit, else 1. Never throws.
  int Run(std::istream& in);

 private:
  std::unique_ptr<ServerState> state_;
};

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_SERVER_H_
