// SPDX-License-Identifier: Apache-2.0
// Drives the language server in-process: a script of messages in, every
// message the server wrote out.
#ifndef BIIMAPS_TESTS_LSP_LSP_TEST_UTIL_H_
#define BIIMAPS_TESTS_LSP_LSP_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <condition_variable>
#include <fstream>
#include <mutex>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "executor/sim/random.h"
#include "lsp/json_rpc.h"
#include "lsp/name_index.h"
#include "lsp/server.h"
#include "lsp/xml_outline.h"

namespace biimaps::lsp::testing {

inline Json Request(int id, const std::string& method, Json params = nullptr) {
  Json m = {{"jsonrpc", "2.0"}, {"id", id}, {"method", method}};
  if (!params.is_null()) m["params"] = std::move(params);
  return m;
}

inline Json Notification(const std::string& method, Json params = nullptr) {
  Json m = {{"jsonrpc", "2.0"}, {"method", method}};
  if (!params.is_null()) m["params"] = std::move(params);
  return m;
}

inline Json Initialize(int id = 1, Json capabilities = Json::object()) {
  return Request(id, "initialize",
                 {{"processId", nullptr}, {"capabilities", capabilities}});
}

inline Json Open(const std::string& uri, const std::string& text,
                 int version = 1) {
  return Notification("textDocument/didOpen", {{"textDocument",
                                                {{"uri", uri},
                                                 {"languageId", "xml"},
                                                 {"version", version},
                                                 {"text", text}}}});
}

inline Json At(int id, const std::string& method, const std::string& uri,
               uint32_t line, uint32_t character, Json extra = Json::object()) {
  Json params = {{"textDocument", {{"uri", uri}}},
                 {"position", {{"line", line}, {"character", character}}}};
  params.update(extra);
  return Request(id, method, params);
}

struct Session {
  int exit_code = -1;
  std::vector<Json> messages;

  // The response to request `id` (null JSON when none).
  [[nodiscard]] Json Response(int id) const {
    for (const Json& m : messages) {
      if (m.contains("id") && m["id"] == id && !m.contains("method")) return m;
    }
    return nullptr;
  }
  // The params of the last publishDiagnostics written before the
  // response to request `id` (null JSON when none). Diagnostics are
  // published when the server is idle or before it answers a request on
  // the document, so this is what the editor showed when the answer came.
  [[nodiscard]] Json PublishedBefore(int id) const {
    Json last;
    for (const Json& m : messages) {
      if (m.contains("id") && m["id"] == id && !m.contains("method")) break;
      if (m.value("method", "") == "textDocument/publishDiagnostics") {
        last = m["params"];
      }
    }
    return last;
  }
  // Every publishDiagnostics params, in order.
  [[nodiscard]] std::vector<Json> Published() const {
    std::vector<Json> out;
    for (const Json& m : messages) {
      if (m.value("method", "") == "textDocument/publishDiagnostics") {
        out.push_back(m["params"]);
      }
    }
    return out;
  }
};

// The bytes of `path`, relative to the source tree ("plans/x.xml").
inline std::string ReadSourceFile(const std::string& path) {
  std::ifstream in(std::string(BIIMAPS_SOURCE_DIR) + "/" + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The outline and the name index as text, every field, for comparing two
// analyses.
inline std::string Render(const XmlOutline& outline) {
  std::ostringstream out;
  for (const XmlElement& e : outline.elements) {
    out << e.name << ' ' << e.begin << ' ' << e.name_end << ' ' << e.tag_end
        << ' ' << e.end << ' ' << e.parent << ' ' << e.tag_closed << " [";
    for (uint32_t c : e.children) out << c << ',';
    out << "]\n";
    for (const XmlAttribute& a : e.attributes) {
      out << "  " << a.name << ' ' << a.name_begin << ' ' << a.name_end << ' '
          << a.has_value << ' ' << a.value_begin << ' ' << a.value_end << " '"
          << a.value << "'\n";
    }
  }
  for (uint32_t r : outline.roots) out << r << ',';
  return out.str();
}

inline std::string Render(const NameIndex& names) {
  std::ostringstream out;
  for (const NameSite& s : names.sites()) {
    out << static_cast<int>(s.kind) << ' ' << s.name << ' ' << s.begin << ' '
        << s.end << ' ' << s.declaration << ' ' << s.element << '\n';
  }
  return out.str();
}

// Diagnostics as text, every field and note, for comparing two analyses.
inline std::string RenderDiagnostics(
    const std::vector<Diagnostic>& diagnostics) {
  std::ostringstream out;
  for (const Diagnostic& d : diagnostics) {
    out << CodeName(d.code) << ' ' << static_cast<int>(d.severity) << ' '
        << d.file << ':' << d.loc.line << ':' << d.loc.column << ' '
        << d.message << " | " << d.help << '\n';
    for (const Note& n : d.notes) {
      out << "  " << n.file << ':' << n.loc.line << ':' << n.loc.column << ' '
          << n.message << '\n';
    }
  }
  return out.str();
}

inline std::vector<Json> ParseFrames(const std::string& bytes) {
  std::istringstream in(bytes);
  std::vector<Json> out;
  while (true) {
    Frame frame = ReadFrame(in);
    if (frame.status != Frame::Status::kOk) break;
    out.push_back(Json::parse(frame.body));
  }
  return out;
}

// Runs the server with `options` as given over `in` until it ends or the
// client says exit; what it wrote, parsed.
inline Session RunServer(std::istream& in, const ServerOptions& options) {
  std::ostringstream out;
  Session session;
  {
    Server server(out, options);
    session.exit_code = server.Run(in);
  }
  session.messages = ParseFrames(out.str());
  return session;
}

// Runs the server over `raw` bytes (frames already made), without the deep
// check.
inline Session ServeRaw(const std::string& raw, ServerOptions options = {}) {
  options.deep_check = false;
  std::istringstream in(raw);
  return RunServer(in, options);
}

inline std::string Framed(const std::vector<Json>& messages) {
  std::ostringstream out;
  for (const Json& m : messages) WriteFrame(out, m);
  return out.str();
}

inline Session Serve(const std::vector<Json>& messages,
                     ServerOptions options = {}) {
  return ServeRaw(Framed(messages), options);
}

// The server's input, written while it serves: reads block until more is
// added or it is closed (for tests that must send a message only once the
// server is in a given state).
class Feed : public std::streambuf {
 public:
  void Add(const std::vector<Json>& messages) {
    {
      std::lock_guard lock(mutex_);
      data_ += Framed(messages);
    }
    more_.notify_all();
  }
  void Close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    more_.notify_all();
  }

 protected:
  int_type underflow() override {
    std::unique_lock lock(mutex_);
    more_.wait(lock, [this] { return read_ < data_.size() || closed_; });
    if (read_ >= data_.size()) return traits_type::eof();
    chunk_ = data_.substr(read_);  // only the reading thread touches chunk_
    read_ = data_.size();
    setg(chunk_.data(), chunk_.data(), chunk_.data() + chunk_.size());
    return traits_type::to_int_type(chunk_[0]);
  }

 private:
  std::mutex mutex_;
  std::condition_variable more_;
  std::string data_;
  size_t read_ = 0;
  bool closed_ = false;
  std::string chunk_;  // only the reading thread touches it
};

// Runs the server with `options` as given (the deep check too, unless they
// turn it off) over what `feed` is given while it serves, until the feed
// is closed or the client says exit.
inline Session ServeFeed(Feed& feed, const ServerOptions& options) {
  std::istream in(&feed);
  return RunServer(in, options);
}

// Opens `text` at `uri`, then replaces the whole text with each of
// `versions` in turn (document versions 2, 3, ...), asking for the
// document's symbols after each (request 100 + k for versions[k]): the
// server publishes a version's diagnostics before it answers a request on
// it. Then shuts down.
inline std::vector<Json> EditScript(const std::string& uri,
                                    const std::string& text,
                                    const std::vector<std::string>& versions) {
  std::vector<Json> script = {Initialize(), Open(uri, text)};
  for (size_t k = 0; k < versions.size(); ++k) {
    const int version = static_cast<int>(k) + 2;
    script.push_back(Notification(
        "textDocument/didChange",
        {{"textDocument", {{"uri", uri}, {"version", version}}},
         {"contentChanges", Json::array({{{"text", versions[k]}}})}}));
    script.push_back(Request(100 + static_cast<int>(k),
                             "textDocument/documentSymbol",
                             {{"textDocument", {{"uri", uri}}}}));
  }
  script.push_back(Request(2, "shutdown"));
  script.push_back(Notification("exit"));
  return script;
}

// Serves an EditScript of `edits` versions with `options` and with
// `reference`, and expects that before each answer both servers had
// published that version's diagnostics, byte for byte the same. (Whether
// the open's were published too depends on timing.)
inline void ExpectSamePublished(const std::vector<Json>& script, int edits,
                                const ServerOptions& options,
                                const ServerOptions& reference) {
  const Session a = Serve(script, options);
  const Session b = Serve(script, reference);
  for (int k = 0; k < edits; ++k) {
    const Json published = a.PublishedBefore(100 + k);
    ASSERT_FALSE(published.is_null()) << k;
    EXPECT_EQ(published.value("version", -1), k + 2);
    EXPECT_EQ(published.dump(), b.PublishedBefore(100 + k).dump()) << k;
  }
}

// Seeded draws for the edit tests (executor/sim/random.h's mixer, so the
// same seed gives the same edits everywhere).
class Draws {
 public:
  explicit Draws(uint64_t seed) : state_(seed) {}
  size_t Below(size_t n) {
    state_ = executor::sim::Mix64(state_);
    return n == 0 ? 0 : static_cast<size_t>(state_ % n);
  }

 private:
  uint64_t state_;
};

}  // namespace biimaps::lsp::testing

#endif  // BIIMAPS_TESTS_LSP_LSP_TEST_UTIL_H_
