// SPDX-License-Identifier: Apache-2.0
#include "compiler/curl_on_demand.h"

#include <dlfcn.h>

#include <cstdarg>
#include <utility>

namespace biimaps::curl_on_demand {

struct CurlFunctions {
  CURLcode (*global_init)(long);
  void (*global_cleanup)();
  CURL* (*easy_init)();
  void (*easy_cleanup)(CURL*);
  CURLcode (*easy_setopt)(CURL*, CURLoption, ...);
  CURLcode (*easy_getinfo)(CURL*, CURLINFO, ...);
  CURLM* (*multi_init)();
  CURLMcode (*multi_cleanup)(CURLM*);
  CURLMcode (*multi_add_handle)(CURLM*, CURL*);
  CURLMcode (*multi_remove_handle)(CURLM*, CURL*);
  CURLMcode (*multi_perform)(CURLM*, int*);
  CURLMcode (*multi_fdset)(CURLM*, fd_set*, fd_set*, fd_set*, int*);
  CURLMcode (*multi_timeout)(CURLM*, long*);
  CURLMsg* (*multi_info_read)(CURLM*, int*);
  curl_slist* (*slist_append)(curl_slist*, const char*);
  void (*slist_free_all)(curl_slist*);
};

namespace {

// Resolves `name` from `library` into `slot`; false, with the reason in
// `error`, if it is missing.
template <typename F>
bool Resolve(void* library, const char* name, F& slot, std::string& error) {
  void* symbol = dlsym(library, name);
  if (symbol == nullptr) {
    error = std::string("no ") + name + " in the loaded libcurl";
    return false;
  }
  // POSIX guarantees that a dlsym result converts to a function pointer.
  slot = reinterpret_cast<F>(symbol);
  return true;
}

bool ResolveAll(void* library, CurlFunctions& f, std::string& error) {
  return Resolve(library, "curl_global_init", f.global_init, error) &&
         Resolve(library, "curl_global_cleanup", f.global_cleanup, error) &&
         Resolve(library, "curl_easy_init", f.easy_init, error) &&
         Resolve(library, "curl_easy_cleanup", f.easy_cleanup, error) &&
         Resolve(library, "curl_easy_setopt", f.easy_setopt, error) &&
         Resolve(library, "curl_easy_getinfo", f.easy_getinfo, error) &&
         Resolve(library, "curl_multi_init", f.multi_init, error) &&
         Resolve(library, "curl_multi_cleanup", f.multi_cleanup, error) &&
         Resolve(library, "curl_multi_add_handle", f.multi_add_handle, error) &&
         Resolve(library, "curl_multi_remove_handle", f.multi_remove_handle,
                 error) &&
         Resolve(library, "curl_multi_perform", f.multi_perform, error) &&
         Resolve(library, "curl_multi_fdset", f.multi_fdset, error) &&
         Resolve(library, "curl_multi_timeout", f.multi_timeout, error) &&
         Resolve(library, "curl_multi_info_read", f.multi_info_read, error) &&
         Resolve(library, "curl_slist_append", f.slist_append, error) &&
         Resolve(library, "curl_slist_free_all", f.slist_free_all, error);
}

}  // namespace

CurlLoader::CurlLoader(std::string soname) : soname_(std::move(soname)) {}

// The library stays loaded: curl may have started threads (its resolver)
// and registered handlers that point into it.
CurlLoader::~CurlLoader() = default;

CURLcode CurlLoader::GlobalInit(long flags) {
  std::lock_guard lock(mutex_);
  if (const CurlFunctions* f = functions_.load()) return f->global_init(flags);
  if (!error_.empty()) return CURLE_FAILED_INIT;
  ++recorded_inits_;
  recorded_flags_ |= flags;
  return CURLE_OK;
}

void CurlLoader::GlobalCleanup() {
  std::lock_guard lock(mutex_);
  if (const CurlFunctions* f = functions_.load()) {
    f->global_cleanup();
  } else if (recorded_inits_ > 0) {
    --recorded_inits_;
  }
}

const CurlFunctions* CurlLoader::Get() {
  std::call_once(once_, [this] { Load(); });
  return functions_.load();
}

bool CurlLoader::loaded() const { return functions_.load() != nullptr; }

std::string CurlLoader::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

// RTLD_LOCAL: curl's symbols stay out of the global scope, where they
// would meet this file's functions of the same names. The recorded
// global inits are replayed under the lock, so one that GlobalInit
// records meanwhile is either replayed here or forwarded after.
void CurlLoader::Load() {
  void* library = dlopen(soname_.c_str(), RTLD_NOW | RTLD_LOCAL);
  std::lock_guard lock(mutex_);
  if (library == nullptr) {
    const char* why = dlerror();
    error_ = "cannot load " + soname_ + ": " + (why ? why : "dlopen failed");
    return;
  }
  auto table = std::make_unique<CurlFunctions>();
  if (!ResolveAll(library, *table, error_)) return;
  for (int i = 0; i < recorded_inits_; ++i) {
    if (table->global_init(recorded_flags_) != CURLE_OK) {
      error_ = soname_ + ": curl_global_init failed";
      for (int j = 0; j < i; ++j) table->global_cleanup();
      return;
    }
  }
  recorded_inits_ = 0;
  table_ = std::move(table);
  functions_.store(table_.get());
}

CurlLoader& ProcessCurl() {
  // Never destroyed: xerces' Terminate may call curl_global_cleanup from
  // another static destructor.
  static auto* loader = new CurlLoader(kCurlSoname);
  return *loader;
}

}  // namespace biimaps::curl_on_demand

namespace {

using biimaps::curl_on_demand::CurlFunctions;
using biimaps::curl_on_demand::ProcessCurl;

const CurlFunctions* Curl() { return ProcessCurl().Get(); }

// curl_easy_setopt's and curl_easy_getinfo's third argument is, by curl's
// documentation, a long, a function pointer, an object pointer or a
// curl_off_t (setopt), and always a pointer (getinfo); curl itself reads
// it with one va_arg of that type. On x86-64 (System V) and AArch64 each
// of those is one 8-byte integer-class argument, passed in the same
// general register or stack slot, and none is a double: reading it as one
// pointer-sized integer and passing that on hands curl the same bits it
// would have read from the caller.
static_assert(sizeof(void*) == 8 && sizeof(long) == 8 && sizeof(long long) == 8,
              "the va_list forwarding assumes an LP64 target");

}  // namespace

extern "C" {

CURLcode curl_global_init(long flags) {
  return ProcessCurl().GlobalInit(flags);
}

void curl_global_cleanup(void) { ProcessCurl().GlobalCleanup(); }

CURL* curl_easy_init(void) {
  const CurlFunctions* f = Curl();
  return f ? f->easy_init() : nullptr;
}

void curl_easy_cleanup(CURL* handle) {
  // A handle exists only if curl is loaded: no load for a NULL one.
  if (handle == nullptr) return;
  if (const CurlFunctions* f = Curl()) f->easy_cleanup(handle);
}

CURLcode curl_easy_setopt(CURL* handle, CURLoption option, ...) {
  va_list args;
  va_start(args, option);
  const unsigned long long parameter = va_arg(args, unsigned long long);
  va_end(args);
  if (handle == nullptr) return CURLE_BAD_FUNCTION_ARGUMENT;
  const CurlFunctions* f = Curl();
  if (f == nullptr) return CURLE_FAILED_INIT;
  return f->easy_setopt(handle, option, parameter);
}

CURLcode curl_easy_getinfo(CURL* handle, CURLINFO info, ...) {
  va_list args;
  va_start(args, info);
  void* out = va_arg(args, void*);
  va_end(args);
  if (handle == nullptr) return CURLE_BAD_FUNCTION_ARGUMENT;
  const CurlFunctions* f = Curl();
  if (f == nullptr) return CURLE_FAILED_INIT;
  return f->easy_getinfo(handle, info, out);
}

CURLM* curl_multi_init(void) {
  const CurlFunctions* f = Curl();
  return f ? f->multi_init() : nullptr;
}

CURLMcode curl_multi_cleanup(CURLM* multi) {
  if (multi == nullptr) return CURLM_BAD_HANDLE;  // curl's answer too
  const CurlFunctions* f = Curl();
  return f ? f->multi_cleanup(multi) : CURLM_BAD_HANDLE;
}

CURLMcode curl_multi_add_handle(CURLM* multi, CURL* easy) {
  if (multi == nullptr) return CURLM_BAD_HANDLE;  // curl's answer too
  const CurlFunctions* f = Curl();
  return f ? f->multi_add_handle(multi, easy) : CURLM_BAD_HANDLE;
}

CURLMcode curl_multi_remove_handle(CURLM* multi, CURL* easy) {
  if (multi == nullptr) return CURLM_BAD_HANDLE;  // curl's answer too
  const CurlFunctions* f = Curl();
  return f ? f->multi_remove_handle(multi, easy) : CURLM_BAD_HANDLE;
}

CURLMcode curl_multi_perform(CURLM* multi, int* running_handles) {
  if (multi == nullptr) return CURLM_BAD_HANDLE;  // curl's answer too
  const CurlFunctions* f = Curl();
  return f ? f->multi_perform(multi, running_handles) : CURLM_BAD_HANDLE;
}

CURLMcode curl_multi_fdset(CURLM* multi, fd_set* read_fd_set,
                           fd_set* write_fd_set, fd_set* exc_fd_set,
                           int* max_fd) {
  if (multi == nullptr) return CURLM_BAD_HANDLE;
  const CurlFunctions* f = Curl();
  if (f == nullptr) return CURLM_BAD_HANDLE;
  return f->multi_fdset(multi, read_fd_set, write_fd_set, exc_fd_set, max_fd);
}

CURLMcode curl_multi_timeout(CURLM* multi, long* milliseconds) {
  if (multi == nullptr) return CURLM_BAD_HANDLE;  // curl's answer too
  const CurlFunctions* f = Curl();
  return f ? f->multi_timeout(multi, milliseconds) : CURLM_BAD_HANDLE;
}

CURLMsg* curl_multi_info_read(CURLM* multi, int* msgs_in_queue) {
  const CurlFunctions* f = Curl();
  if (f == nullptr) {
    if (msgs_in_queue != nullptr) *msgs_in_queue = 0;
    return nullptr;
  }
  return f->multi_info_read(multi, msgs_in_queue);
}

curl_slist* curl_slist_append(curl_slist* list, const char* string) {
  const CurlFunctions* f = Curl();
  return f ? f->slist_append(list, string) : nullptr;
}

void curl_slist_free_all(curl_slist* list) {
  // A list exists only if curl is loaded: no load for a NULL one.
  if (list == nullptr) return;
  if (const CurlFunctions* f = Curl()) f->slist_free_all(list);
}

}  // extern "C"
