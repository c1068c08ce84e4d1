// SPDX-License-Identifier: Apache-2.0
#include <biimaps/version.h>
#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>

#include "cli/draw_module.h"
#include "cli/draw_module_abi.h"

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;

// The module's API, or why there is none.
struct Loaded {
  const BiimapsDrawApi* api = nullptr;
  std::string error;
};

Loaded Open(const std::string& path) {
  if (path.empty()) {
    return {nullptr,
            "cannot find the drawing module: the path of the "
            "running executable is unknown (set BIIMAPS_DRAW_MODULE)"};
  }
  // RTLD_LOCAL: Graphviz's symbols stay out of the executable's scope.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    return {nullptr, "cannot load the drawing module " + path + ": " +
                         (why != nullptr ? why : "unknown error")};
  }
  using Entry = const BiimapsDrawApi* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, kBiimapsDrawEntry));
  const BiimapsDrawApi* api = entry != nullptr ? entry() : nullptr;
  if (api == nullptr) {
    dlclose(handle);
    return {nullptr, "cannot use " + path +
                         ": it is not a biimaps drawing module (no " +
                         kBiimapsDrawEntry + ")"};
  }
  if (api->abi_version != kBiimapsDrawAbiVersion ||
      api->biimaps_version == nullptr ||
      std::strcmp(api->biimaps_version, BIIMAPS_VERSION) != 0) {
    std::string other =
        api->biimaps_version != nullptr ? api->biimaps_version : "?";
    dlclose(handle);
    return {nullptr, "cannot use the drawing module " + path +
                         ": it was built for biimaps " + other +
                         ", this is biimaps " + BIIMAPS_VERSION};
  }
  // Never closed: Graphviz keeps global state for the process.
  return {api, ""};
}

// Loads once per path; a failure is retried (the file may appear).
Loaded Module() {
  static std::mutex mutex;
  static std::map<std::string, const BiimapsDrawApi*> loaded;
  const std::string path = DrawModulePath();
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = loaded.find(path); it != loaded.end()) return {it->second, ""};
  Loaded result = Open(path);
  if (result.api != nullptr) loaded.emplace(path, result.api);
  return result;
}

// Runs one module call; its bytes become `out` or the error message.
template <typename Call>
Status Run(std::string& out, Call call) {
  out.clear();
  const Loaded module = Module();
  if (module.api == nullptr) {
    return {StatusCode::kRenderError, module.error};
  }
  BiimapsDrawBytes bytes{nullptr, 0};
  const int rc = call(*module.api, &bytes);
  std::string text(bytes.data != nullptr ? bytes.data : "", bytes.size);
  module.api->free_bytes(&bytes);
  if (rc != 0) return {StatusCode::kRenderError, std::move(text)};
  out = std::move(text);
  return {};
}

}  // namespace

std::string DrawModulePath() {
  if (const char* env = std::getenv("BIIMAPS_DRAW_MODULE");
      env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) return "";
  return (self.parent_path() / BIIMAPS_DRAW_MODULE_RELATIVE)
      .lexically_normal()
      .string();
}

Status RenderDotInModule(std::string_view dot, bool png, std::string& out) {
  return Run(out, [&](const BiimapsDrawApi& api, BiimapsDrawBytes* bytes) {
    return api.render_dot(dot.data(), dot.size(), png ? 1 : 0, bytes);
  });
}

Status SvgToPngInModule(std::string_view svg, std::string& out) {
  return Run(out, [&](const BiimapsDrawApi& api, BiimapsDrawBytes* bytes) {
    return api.svg_to_png(svg.data(), svg.size(), bytes);
  });
}

}  // namespace biimaps::cli
