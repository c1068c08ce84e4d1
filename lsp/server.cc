// SPDX-License-Identifier: Apache-2.0
#include "lsp/server.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <istream>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "compiler/file_io.h"
#include "lsp/analysis.h"
#include "lsp/cancel.h"
#include "lsp/document.h"
#include "lsp/features.h"
#include "lsp/json_rpc.h"
#include "lsp/project_config.h"
#include "lsp/schema_shortcut.h"
#include "lsp/uri.h"

namespace biimaps::lsp {

// One item of the main thread's queue. (clang-tidy 14 reports that its
// implicit special members may throw where they must not: the moves,
// which are noexcept for every member, nlohmann::json's included.)
struct Incoming {  // NOLINT(bugprone-exception-escape)
  enum class Kind { kMessage, kBadBody, kEnd, kDeepResult };
  Kind kind = Kind::kEnd;
  Json message;
  std::string error;  // kBadBody, kEnd (a framing error; empty at EOF)
  std::string uri;    // kDeepResult
  uint64_t generation = 0;
  std::vector<Diagnostic> deep;
};

// A deep check to run: the newest linted plan of a document.
struct DeepJob {
  std::string uri;
  uint64_t generation = 0;
  std::shared_ptr<const Plan> plan;
  std::vector<Code> disabled;  // biimaps.toml's, as for the analysis
  uint64_t budget = executor::kDefaultDeepBudget;
};

// What the reader, the worker and the main thread share. Held by
// shared_ptr: a reader blocked on a stream that never ends is left
// behind when the server returns, and must still find it alive.
struct SharedQueue {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Incoming> items;
  std::set<std::string> cancelled;  // ids (dumped JSON) of $/cancelRequest
  // The request the main thread is running (its id, dumped), and whether
  // its cancellation has arrived since it started: the token its features
  // read (lsp/cancel.h).
  std::string running;
  std::atomic<bool> running_cancelled{false};
  bool reader_done = false;

  void Push(Incoming item) {
    {
      std::lock_guard lock(mutex);
      items.push_back(std::move(item));
    }
    ready.notify_all();
  }
};

struct OpenDocument {
  std::unique_ptr<Document> document;
  Analysis analysis;
  bool dirty = true;
  uint64_t generation = 0;
  std::vector<Diagnostic> published;  // front end + linter + deep
  // The text `analysis` is of: what the next version is compared with.
  std::string analysed_text;
  // The last schema-valid version, while later ones are not (Reanalyze).
  SchemaBase schema_base;
  // What biimaps.toml set for `analysis` (lsp/project_config.h).
  PlanSettings settings;
};

class ServerState {
 public:
  ServerState(std::ostream& out, ServerOptions options)
      : out_(out),
        options_(std::move(options)),
        queue_(std::make_shared<SharedQueue>()) {}
  ~ServerState() { StopWorker(); }

  int Run(std::istream& in);

 private:
  void StartReader(std::istream& in);
  void StartWorker();
  void StopWorker();
  void WorkerLoop();
  void RunDeepJob(const DeepJob& job);
  // Stops the deep check running on `uri`, if one is: a newer version
  // supersedes it, or the document closed.
  void StopDeepCheck(const std::string& uri);
  Incoming Pop();
  bool Handle(Incoming& item);  // false: stop serving
  bool HandleMessage(const Json& message);
  void HandleRequest(const Json& id, const std::string& method,
                     const Json& params);
  void RunRequest(const Json& id, const std::string& method,
                  const Json& params);
  void HandleNotification(const std::string& method, const Json& params);
  Json Dispatch(const std::string& method, const Json& params);
  Json Initialize(const Json& params);
  void DidOpen(const Json& params);
  void DidChange(const Json& params);
  void DidClose(const Json& params);
  void AnalyseDirty();
  void AnalysePlan(const std::string& path, OpenDocument& open);
  // A biimaps.toml open in the editor: its own BIM801-803 findings.
  void AnalyseConfig(const std::string& uri, const std::string& path,
                     OpenDocument& open);
  // The problems of the biimaps.toml files read for plans (and not open).
  void PublishConfigProblems();
  void ConfigChanged();
  void Publish(const std::string& uri, OpenDocument& open);
  void DeepResult(Incoming& item);
  OpenDocument& Find(const Json& params);
  void Send(const Json& message);
  void Respond(const Json& id, Json result);
  void RespondError(const Json& id, int code, const std::string& message);

  std::ostream& out_;
  ServerOptions options_;
  std::shared_ptr<SharedQueue> queue_;
  PositionEncoding encoding_ = PositionEncoding::kUtf16;
  bool initialized_ = false;
  bool shutdown_ = false;
  int exit_code_ = 1;
  std::map<std::string, OpenDocument> documents_;
  ProjectConfigs configs_;
  bool watch_files_ = false;  // the client registers file watchers for us
  uint64_t next_generation_ = 1;
  // The worker's slot: the newest job replaces one not yet started.
  std::thread worker_;
  std::mutex job_mutex_;
  std::condition_variable job_ready_;
  std::optional<DeepJob> job_;
  bool stop_worker_ = false;
  // The document whose deep check runs (empty: none), and that check's
  // stop flag (executor::ExploreOptions::stop); both under job_mutex_,
  // the flag also read by the explorer.
  std::string running_deep_uri_;
  std::atomic<bool> deep_stop_{false};
};

namespace {

std::string IdKey(const Json& id) { return id.dump(); }

TextChange ChangeFromJson(const Json& json) {
  TextChange change;
  change.text = json.at("text").get<std::string>();
  if (json.contains("range")) {
    const Json& range = json.at("range");
    change.range = Range{PositionFromJson(range.at("start")),
                         PositionFromJson(range.at("end"))};
  }
  return change;
}

bool OffersUtf8(const Json& params) {
  const Json* general = nullptr;
  if (params.contains("capabilities") && params["capabilities"].is_object() &&
      params["capabilities"].contains("general")) {
    general = &params["capabilities"]["general"];
  }
  if (general == nullptr || !general->is_object() ||
      !general->contains("positionEncodings")) {
    return false;
  }
  const Json& encodings = (*general)["positionEncodings"];
  if (!encodings.is_array()) return false;
  for (const Json& e : encodings) {
    if (e.is_string() && e.get<std::string>() == "utf-8") return true;
  }
  return false;
}

// Whether the client can register file watchers when asked
// (workspace.didChangeWatchedFiles.dynamicRegistration).
bool WatchesFiles(const Json& params) {
  const Json* at = &params;
  for (const char* key :
       {"capabilities", "workspace", "didChangeWatchedFiles"}) {
    if (!at->is_object() || !at->contains(key)) return false;
    at = &(*at)[key];
  }
  return at->is_object() && at->value("dynamicRegistration", false) == true;
}

}  // namespace

void ServerState::StartReader(std::istream& in) {
  // std::cin is tied to std::cout: every read would flush the output from
  // the reader's thread while the main thread writes to it.
  in.tie(nullptr);
  std::shared_ptr<SharedQueue> queue = queue_;
  std::thread([queue, &in] {
    while (true) {
      Frame frame = ReadFrame(in);
      if (frame.status != Frame::Status::kOk) {
        Incoming end;
        end.error = frame.error;
        std::lock_guard lock(queue->mutex);
        queue->items.push_back(std::move(end));
        queue->reader_done = true;
        queue->ready.notify_all();
        return;
      }
      Incoming item;
      Json message = Json::parse(frame.body, nullptr, false);
      if (message.is_discarded()) {
        item.kind = Incoming::Kind::kBadBody;
        item.error = "the message is not JSON";
      } else {
        item.kind = Incoming::Kind::kMessage;
        item.message = std::move(message);
      }
      std::lock_guard lock(queue->mutex);
      const Json& m = item.message;
      if (m.is_object() && m.value("method", "") == "$/cancelRequest" &&
          m.contains("params") && m["params"].is_object() &&
          m["params"].contains("id")) {
        std::string key = IdKey(m["params"]["id"]);
        if (key == queue->running) {
          queue->running_cancelled.store(true, std::memory_order_relaxed);
        } else {
          queue->cancelled.insert(std::move(key));
        }
      }
      queue->items.push_back(std::move(item));
      queue->ready.notify_all();
    }
  }).detach();
}

void ServerState::StartWorker() {
  worker_ = std::thread([this] { WorkerLoop(); });
}

void ServerState::StopWorker() {
  {
    std::lock_guard lock(job_mutex_);
    stop_worker_ = true;
    deep_stop_.store(true);  // a running check ends at its next state
  }
  job_ready_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void ServerState::WorkerLoop() {
  std::unique_lock lock(job_mutex_);
  while (true) {
    job_ready_.wait(lock, [this] { return stop_worker_ || job_.has_value(); });
    if (stop_worker_) return;
    // Debounce: a newer job arriving during the pause replaces this one.
    uint64_t generation = job_->generation;
    std::string uri = job_->uri;
    bool replaced = job_ready_.wait_for(lock, options_.deep_delay, [&] {
      return stop_worker_ || !job_ || job_->generation != generation ||
             job_->uri != uri;
    });
    if (stop_worker_) return;
    if (replaced) continue;
    DeepJob job = std::move(*job_);
    job_.reset();
    running_deep_uri_ = job.uri;
    deep_stop_.store(false);
    lock.unlock();
    RunDeepJob(job);
    lock.lock();
    running_deep_uri_.clear();
  }
}

void ServerState::RunDeepJob(const DeepJob& job) {
  if (options_.on_deep_start) options_.on_deep_start(job.uri, deep_stop_);
  Incoming result;
  result.kind = Incoming::Kind::kDeepResult;
  result.uri = job.uri;
  result.generation = job.generation;
  bool stopped = false;
  try {
    DeepSettings settings;
    settings.disabled = job.disabled;
    settings.budget = job.budget;
    settings.stop = &deep_stop_;
    DeepOutcome outcome = DeepCheck(*job.plan, settings);
    stopped = outcome.stopped;
    result.deep = std::move(outcome.diagnostics);
  } catch (const std::exception&) {
    // Out of memory in the explorer: the fast diagnostics stand.
  }
  if (options_.on_deep_end) options_.on_deep_end(job.uri, stopped);
  // A stopped check's findings are partial, and of a version already
  // superseded: nothing to hand back.
  if (!stopped) queue_->Push(std::move(result));
}

void ServerState::StopDeepCheck(const std::string& uri) {
  std::lock_guard lock(job_mutex_);
  if (running_deep_uri_ == uri) deep_stop_.store(true);
}

Incoming ServerState::Pop() {
  std::unique_lock lock(queue_->mutex);
  queue_->ready.wait(lock, [this] { return !queue_->items.empty(); });
  Incoming item = std::move(queue_->items.front());
  queue_->items.pop_front();
  return item;
}

int ServerState::Run(std::istream& in) {
  StartReader(in);
  if (options_.deep_check) StartWorker();
  while (true) {
    Incoming item = Pop();
    if (!Handle(item)) break;
    bool idle = false;
    {
      std::lock_guard lock(queue_->mutex);
      idle = queue_->items.empty();
    }
    if (idle) AnalyseDirty();
  }
  StopWorker();
  // Give a reader at the end of its stream the chance to finish, so an
  // in-process caller may destroy the stream; one blocked on a stream that
  // stays open holds only the shared queue.
  std::unique_lock lock(queue_->mutex);
  queue_->ready.wait_for(lock, std::chrono::milliseconds(200),
                         [this] { return queue_->reader_done; });
  return exit_code_;
}

bool ServerState::Handle(Incoming& item) {
  switch (item.kind) {
    case Incoming::Kind::kEnd:
      // A client that disconnects without exit: exit code 1 (or 0 after
      // shutdown), as for exit.
      exit_code_ = shutdown_ ? 0 : 1;
      return false;
    case Incoming::Kind::kBadBody:
      RespondError(nullptr, kParseError, item.error);
      return true;
    case Incoming::Kind::kDeepResult:
      DeepResult(item);
      return true;
    case Incoming::Kind::kMessage:
      return HandleMessage(item.message);
  }
  return true;
}

bool ServerState::HandleMessage(const Json& message) {
  if (!message.is_object() || !message.contains("method") ||
      !message["method"].is_string()) {
    // A response to a request we never sent is ignored; anything else
    // that is not a request or notification is invalid.
    if (message.is_object() && message.contains("id") &&
        (message.contains("result") || message.contains("error"))) {
      return true;
    }
    Json id =
        message.is_object() && message.contains("id") ? message["id"] : Json();
    RespondError(id, kInvalidRequest, "not a JSON-RPC request");
    return true;
  }
  const std::string method = message["method"].get<std::string>();
  const Json params = message.value("params", Json::object());
  if (message.contains("id")) {
    const Json& id = message["id"];
    if (!id.is_string() && !id.is_number_integer()) {
      RespondError(nullptr, kInvalidRequest, "bad request id");
      return true;
    }
    HandleRequest(id, method, params);
    return true;
  }
  if (method == "exit") {
    exit_code_ = shutdown_ ? 0 : 1;
    return false;
  }
  HandleNotification(method, params);
  return true;
}

void ServerState::HandleRequest(const Json& id, const std::string& method,
                                const Json& params) {
  bool cancelled = false;
  {
    std::lock_guard lock(queue_->mutex);
    cancelled = queue_->cancelled.erase(IdKey(id)) > 0;
    queue_->running = cancelled ? std::string() : IdKey(id);
    queue_->running_cancelled.store(false, std::memory_order_relaxed);
  }
  if (cancelled) {
    RespondError(id, kRequestCancelled, "cancelled");
    return;
  }
  if (options_.on_request_start) {
    options_.on_request_start(id, CancelToken(&queue_->running_cancelled));
  }
  RunRequest(id, method, params);
  std::lock_guard lock(queue_->mutex);
  queue_->running.clear();
}

void ServerState::RunRequest(const Json& id, const std::string& method,
                             const Json& params) {
  if (method == "initialize") {
    if (initialized_) {
      RespondError(id, kInvalidRequest, "initialize was already sent");
      return;
    }
    Respond(id, Initialize(params));
    return;
  }
  if (!initialized_) {
    RespondError(id, kServerNotInitialized, "initialize first");
    return;
  }
  if (shutdown_) {
    RespondError(id, kInvalidRequest, "the server is shutting down");
    return;
  }
  try {
    Respond(id, Dispatch(method, params));
  } catch (const Cancelled&) {
    RespondError(id, kRequestCancelled, "cancelled while running");
  } catch (const RequestError& e) {
    RespondError(id, e.code, e.what());
  } catch (const Json::exception& e) {
    RespondError(id, kInvalidParams, std::string("bad params: ") + e.what());
  } catch (const std::exception& e) {
    RespondError(id, kInternalError, e.what());
  }
}

Json ServerState::Dispatch(const std::string& method, const Json& params) {
  if (method == "shutdown") {
    shutdown_ = true;
    return nullptr;
  }
  using Feature = Json (*)(const FeatureContext&, const Json&);
  static const std::map<std::string, Feature> kFeatures = {
      {"textDocument/hover", Hover},
      {"textDocument/definition", Definition},
      {"textDocument/references", References},
      {"textDocument/prepareRename", PrepareRename},
      {"textDocument/rename", Rename},
      {"textDocument/completion", Completion},
      {"textDocument/documentSymbol",
       [](const FeatureContext& c, const Json&) { return DocumentSymbols(c); }},
      {"textDocument/codeAction", CodeActions},
      {"textDocument/formatting", Formatting},
  };
  auto it = kFeatures.find(method);
  if (it == kFeatures.end()) {
    throw RequestError(kMethodNotFound, "unknown method '" + method + "'");
  }
  OpenDocument& open = Find(params);
  if (open.dirty) AnalyseDirty();
  FeatureContext context{*open.document, open.analysis, encoding_,
                         open.published,
                         CancelToken(&queue_->running_cancelled)};
  return it->second(context, params);
}

Json ServerState::Initialize(const Json& params) {
  initialized_ = true;
  watch_files_ = WatchesFiles(params);
  encoding_ =
      OffersUtf8(params) ? PositionEncoding::kUtf8 : PositionEncoding::kUtf16;
  Json capabilities = {
      {"positionEncoding",
       encoding_ == PositionEncoding::kUtf8 ? "utf-8" : "utf-16"},
      {"textDocumentSync",
       {{"openClose", true},
        {"change", 2},
        {"save", {{"includeText", false}}}}},
      {"hoverProvider", true},
      {"definitionProvider", true},
      {"referencesProvider", true},
      {"renameProvider", {{"prepareProvider", true}}},
      {"completionProvider",
       {{"triggerCharacters", {"<", " ", "\""}}, {"resolveProvider", false}}},
      {"documentSymbolProvider", true},
      {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
      {"documentFormattingProvider", true},
  };
  return {{"capabilities", capabilities},
          {"serverInfo", {{"name", "biimaps"}, {"version", BIIMAPS_VERSION}}}};
}

void ServerState::HandleNotification(const std::string& method,
                                     const Json& params) {
  if (!initialized_ || shutdown_) return;  // dropped, as the protocol says
  try {
    if (method == "textDocument/didOpen") {
      DidOpen(params);
    } else if (method == "textDocument/didChange") {
      DidChange(params);
    } else if (method == "textDocument/didClose") {
      DidClose(params);
    } else if (method == "textDocument/didSave") {
      OpenDocument& open = Find(params);
      open.dirty = true;  // re-check at once, deep check included
      if (IsConfigPath(PathOfUri(open.document->uri()))) ConfigChanged();
    } else if (method == "workspace/didChangeWatchedFiles") {
      ConfigChanged();
    } else if (method == "initialized" && watch_files_) {
      // Ask to hear of every biimaps.toml that changes on disk.
      Json watcher = {{"globPattern", "**/biimaps.toml"}};
      Send({{"jsonrpc", "2.0"},
            {"id", "biimaps-watch-config"},
            {"method", "client/registerCapability"},
            {"params",
             {{"registrations",
               Json::array({{{"id", "biimaps-watch-config"},
                             {"method", "workspace/didChangeWatchedFiles"},
                             {"registerOptions",
                              {{"watchers", Json::array({watcher})}}}}})}}}});
    }
    // initialized, $/cancelRequest (seen by the reader), $/setTrace and
    // unknown notifications need nothing.
  } catch (const std::exception& e) {
    // A notification has no response: say what was wrong in the log.
    Send({{"jsonrpc", "2.0"},
          {"method", "window/logMessage"},
          {"params",
           {{"type", 1},
            {"message", "biimaps: " + method + " ignored: " + e.what()}}}});
  }
}

void ServerState::DidOpen(const Json& params) {
  const Json& item = params.at("textDocument");
  std::string uri = item.at("uri").get<std::string>();
  OpenDocument& open = documents_[uri];
  open.document =
      std::make_unique<Document>(uri, item.at("text").get<std::string>(),
                                 item.value("version", int64_t{0}));
  open.dirty = true;
}

void ServerState::DidChange(const Json& params) {
  OpenDocument& open = Find(params);
  for (const Json& change : params.at("contentChanges")) {
    open.document->Apply(ChangeFromJson(change), encoding_);
  }
  const Json& item = params.at("textDocument");
  if (item.contains("version") && item["version"].is_number_integer()) {
    open.document->SetVersion(item["version"].get<int64_t>());
  }
  open.dirty = true;
  StopDeepCheck(open.document->uri());
}

void ServerState::ConfigChanged() {
  configs_.Forget();
  for (auto& [uri, open] : documents_) open.dirty = true;
}

void ServerState::DidClose(const Json& params) {
  std::string uri = params.at("textDocument").at("uri").get<std::string>();
  if (documents_.erase(uri) == 0) return;
  StopDeepCheck(uri);
  // Clear what the editor shows for a closed file.
  Send({{"jsonrpc", "2.0"},
        {"method", "textDocument/publishDiagnostics"},
        {"params", {{"uri", uri}, {"diagnostics", Json::array()}}}});
}

OpenDocument& ServerState::Find(const Json& params) {
  std::string uri = params.at("textDocument").at("uri").get<std::string>();
  auto it = documents_.find(uri);
  if (it == documents_.end()) {
    throw RequestError(kInvalidParams, "document '" + uri + "' is not open");
  }
  return it->second;
}

void ServerState::AnalyseDirty() {
  for (auto& [uri, open] : documents_) {
    if (!open.dirty) continue;
    open.dirty = false;
    StopDeepCheck(uri);  // of the version this one supersedes
    const std::string path = PathOfUri(uri);
    if (IsConfigPath(path)) {
      AnalyseConfig(uri, path, open);
      continue;
    }
    open.settings =
        options_.project_config ? configs_.For(path) : PlanSettings{};
    // The last version's plan is freed at the end of this iteration, once
    // the new diagnostics are out: freeing a big plan takes milliseconds
    // the editor need not wait for.
    const std::shared_ptr<const Plan> superseded = open.analysis.plan;
    AnalysePlan(path, open);
    open.generation = next_generation_++;
    open.published = open.analysis.diagnostics;
    Publish(uri, open);
    if (options_.deep_check && open.settings.deep &&
        WantsDeepCheck(open.analysis)) {
      {
        std::lock_guard lock(job_mutex_);
        job_ = DeepJob{uri, open.generation, open.analysis.plan,
                       open.settings.disabled, open.settings.deep_budget};
      }
      job_ready_.notify_all();
    }
  }
  PublishConfigProblems();
}

void ServerState::AnalysePlan(const std::string& path, OpenDocument& open) {
  const std::string& text = open.document->text();
  AnalyzeOptions how;
  how.disabled = open.settings.disabled;
  if (options_.incremental) {
    how.lines = open.document->lines().map();
    open.analysis =
        Reanalyze(std::move(open.analysis), open.analysed_text, text, path, how,
                  options_.schema_shortcut, &open.schema_base);
  } else {
    // Every version from scratch, but for the schema shortcut
    // (lsp/schema_shortcut.h), as before lsp/incremental.h.
    how.known_schema_valid =
        options_.schema_shortcut && open.analysis.schema_valid &&
        KnownSchemaValid(open.analysed_text, open.analysis.outline, text);
    open.analysis = Analyze(text, path, how);
  }
  open.analysed_text = text;
}

void ServerState::AnalyseConfig(const std::string& uri, const std::string& path,
                                OpenDocument& open) {
  // The editor's text, saved or not; the plans go by the file on disk,
  // as `biimaps lint` would.
  open.analysis = Analysis{};
  open.analysis.locations = open.document->lines().map();
  open.analysed_text = open.document->text();
  open.generation = next_generation_++;
  open.published = CheckConfigText(open.document->text(), path);
  Publish(uri, open);
}

void ServerState::PublishConfigProblems() {
  for (ConfigProblems& problems : configs_.TakeChanged()) {
    const std::string uri = UriOfPath(problems.path);
    if (documents_.count(uri) > 0) continue;  // the open text's stand
    std::string text;
    bool too_large = false;
    (void)ReadFileBytes(problems.path, uint64_t{1} << 20, text, too_large);
    const Document document(uri, text, 0);
    Json diagnostics = Json::array();
    for (const Diagnostic& d : problems.diagnostics) {
      diagnostics.push_back(DiagnosticJson(d, document, *document.lines().map(),
                                           encoding_,
                                           options_.diagnostics_doc_url));
    }
    Send({{"jsonrpc", "2.0"},
          {"method", "textDocument/publishDiagnostics"},
          {"params", {{"uri", uri}, {"diagnostics", std::move(diagnostics)}}}});
  }
  for (const std::string& error : configs_.TakeErrors()) {
    Send({{"jsonrpc", "2.0"},
          {"method", "window/logMessage"},
          {"params", {{"type", 1}, {"message", "biimaps: " + error}}}});
  }
}

void ServerState::DeepResult(Incoming& item) {
  auto it = documents_.find(item.uri);
  if (it == documents_.end() || it->second.generation != item.generation ||
      it->second.dirty || item.deep.empty()) {
    // Superseded by an edit (analysed or not yet: the analysis's line map
    // is then of the old text), closed, or nothing found.
    return;
  }
  OpenDocument& open = it->second;
  for (Diagnostic& d : item.deep) open.published.push_back(std::move(d));
  Publish(item.uri, open);
}

void ServerState::Publish(const std::string& uri, OpenDocument& open) {
  std::vector<Diagnostic> sorted = open.published;
  SortDiagnostics(sorted);
  if (open.settings.werror) {  // biimaps.toml: warnings fail the plan
    for (Diagnostic& d : sorted) {
      if (d.severity == Severity::kWarning) d.severity = Severity::kError;
    }
  }
  Json diagnostics = Json::array();
  for (const Diagnostic& d : sorted) {
    diagnostics.push_back(DiagnosticJson(d, *open.document,
                                         *open.analysis.locations, encoding_,
                                         options_.diagnostics_doc_url));
  }
  Send({{"jsonrpc", "2.0"},
        {"method", "textDocument/publishDiagnostics"},
        {"params",
         {{"uri", uri},
          {"version", open.document->version()},
          {"diagnostics", std::move(diagnostics)}}}});
}

void ServerState::Send(const Json& message) { WriteFrame(out_, message); }

void ServerState::Respond(const Json& id, Json result) {
  Send({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
}

void ServerState::RespondError(const Json& id, int code,
                               const std::string& message) {
  Send({{"jsonrpc", "2.0"},
        {"id", id},
        {"error", {{"code", code}, {"message", message}}}});
}

Server::Server(std::ostream& out, ServerOptions options)
    : state_(std::make_unique<ServerState>(out, std::move(options))) {}

Server::~Server() = default;

int Server::Run(std::istream& in) {
  try {
    return state_->Run(in);
  } catch (...) {
    return 1;
  }
}

}  // namespace biimaps::lsp
