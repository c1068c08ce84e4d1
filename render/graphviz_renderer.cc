// SPDX-License-Identifier: Apache-2.0
#include "render/graphviz_renderer.h"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <memory>
#include <mutex>
#include <optional>

namespace biimaps::render {
namespace {

// Graphviz's global state (error level, error function, lexer, plugin
// registry) is shared by every context: one render at a time.
std::mutex& GraphvizMutex() {
  static std::mutex mutex;
  return mutex;
}

// Graphviz's messages while a render runs; guarded by GraphvizMutex().
std::string* g_messages = nullptr;

int CollectMessage(char* text) {
  if (g_messages != nullptr && text != nullptr) g_messages->append(text);
  return 0;
}

// Routes Graphviz's messages into `messages` for the lifetime of the
// object and restores the previous handler afterwards.
class MessageCapture {
 public:
  explicit MessageCapture(std::string& messages)
      : previous_(agseterrf(&CollectMessage)), level_(agseterr(AGWARN)) {
    g_messages = &messages;
  }
  ~MessageCapture() {
    g_messages = nullptr;
    agseterr(level_);
    agseterrf(previous_);
  }
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;

 private:
  agusererrf previous_;
  agerrlevel_t level_;
};

struct ContextDeleter {
  void operator()(GVC_t* gvc) const { gvFreeContext(gvc); }
};
struct GraphDeleter {
  void operator()(Agraph_t* graph) const { agclose(graph); }
};

// Splits Graphviz's messages into lines; true when one is an error.
bool SplitMessages(const std::string& messages,
                   std::vector<std::string>& lines) {
  bool error = false;
  size_t start = 0;
  while (start < messages.size()) {
    size_t end = messages.find('\n', start);
    if (end == std::string::npos) end = messages.size();
    std::string line = messages.substr(start, end - start);
    if (!line.empty()) {
      error |= line.starts_with("Error");
      lines.push_back(std::move(line));
    }
    start = end + 1;
  }
  return error;
}

Status Failure(std::string_view step, const std::vector<std::string>& lines) {
  std::string message = "graphviz could not " + std::string(step);
  for (const std::string& line : lines) message += "\n  " + line;
  return {StatusCode::kRenderError, std::move(message)};
}

}  // namespace

std::string_view ImageFormatName(ImageFormat format) {
  return format == ImageFormat::kPng ? "png" : "svg";
}

namespace {

// The render itself, under the mutex with messages captured. Returns the
// failing step, if any.
std::optional<std::string> RenderLocked(std::string_view dot,
                                        ImageFormat format, std::string& out) {
  std::unique_ptr<GVC_t, ContextDeleter> gvc(gvContext());
  if (!gvc) return "create a context";
  const std::string text(dot);  // agmemread wants a terminated string
  std::unique_ptr<Agraph_t, GraphDeleter> graph(agmemread(text.c_str()));
  if (!graph) return "read the DOT";
  if (gvLayout(gvc.get(), graph.get(), "dot") != 0) return "lay out the graph";
  char* data = nullptr;
  unsigned int length = 0;
  const std::string name(ImageFormatName(format));
  const int rc =
      gvRenderData(gvc.get(), graph.get(), name.c_str(), &data, &length);
  if (rc == 0 && data != nullptr) out.assign(data, length);
  if (data != nullptr) gvFreeRenderData(data);
  const int freed = gvFreeLayout(gvc.get(), graph.get());
  if (rc != 0 || data == nullptr) return "render " + name;
  if (freed != 0) return "free the layout";
  return std::nullopt;
}

}  // namespace

Status RenderDot(std::string_view dot, ImageFormat format, std::string& out,
                 std::vector<std::string>* warnings) {
  out.clear();
  std::lock_guard<std::mutex> lock(GraphvizMutex());
  std::string messages;
  std::optional<std::string> failed;
  {
    MessageCapture capture(messages);
    failed = RenderLocked(dot, format, out);
  }
  std::vector<std::string> lines;
  const bool error = SplitMessages(messages, lines);
  if (!failed && error) failed = "render without errors";
  if (failed) {
    out.clear();
    return Failure(*failed, lines);
  }
  if (warnings != nullptr) {
    warnings->insert(warnings->end(), lines.begin(), lines.end());
  }
  return {};
}

}  // namespace biimaps::render
