// SPDX-License-Identifier: Apache-2.0
// libcurl on demand: the sixteen libcurl functions that Debian's static
// xerces-c (libxerces-c.a, its CurlNetAccessor and CurlURLInputStream)
// calls, defined here, so that an executable linked with that archive
// does not link libcurl and the ~30 libraries libcurl pulls in
// (docs/performance.md, "Start-up"; docs/design.md,
// "Dependencies"). biimaps never lets xerces fetch anything (docs/limits.md),
// so in practice libcurl is never loaded; if it is ever asked, it works:
//
// - curl_global_init only records its flags (and how many times it was
//   called) and returns CURLE_OK: xerces calls it from
//   XMLPlatformUtils::Initialize, in every process.
// - The first call of any other function loads kCurlSoname with dlopen
//   (once, std::call_once), replays the recorded curl_global_init calls
//   with their flags, and from then on every function forwards to the
//   real one, curl_global_init and curl_global_cleanup included.
// - If libcurl cannot be loaded (or its global init fails), every
//   function fails as curl documents failure: NULL handles and lists,
//   CURLE_FAILED_INIT, CURLM_BAD_HANDLE; xerces turns those into its
//   own NetAccessorException. A NULL handle or list is answered as curl
//   answers it, without loading anything. curl_global_cleanup before any load
//   only takes back one recorded init.
// Thread-safe. The declarations below have curl.h's C signatures (curl's
// headers are not installed: libcurl*-dev is not a build dependency); the
// handle types are opaque, as curl.h makes them for applications.
#ifndef BIIMAPS_COMPILER_CURL_ON_DEMAND_H_
#define BIIMAPS_COMPILER_CURL_ON_DEMAND_H_

#include <sys/select.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

extern "C" {

// curl.h's types, as an application sees them. The enums are int-sized
// in C; only the values this file and its tests use are named.
using CURL = void;
using CURLM = void;
struct curl_slist;
struct CURLMsg;
// NOLINTBEGIN(readability-identifier-naming): curl.h's names.
enum CURLcode : int {
  CURLE_OK = 0,
  CURLE_FAILED_INIT = 2,
  CURLE_BAD_FUNCTION_ARGUMENT = 43,
};
enum CURLMcode : int {
  CURLM_OK = 0,
  CURLM_BAD_HANDLE = 1,
};
// NOLINTEND(readability-identifier-naming)
// Enums in curl.h too; int here, the same in the C ABI, because an enum
// as va_start's last named argument undergoes promotion in C++.
using CURLoption = int;
using CURLINFO = int;

CURLcode curl_global_init(long flags);
void curl_global_cleanup(void);
CURL* curl_easy_init(void);
void curl_easy_cleanup(CURL* handle);
// The one argument after `option` / `info` is forwarded unchanged; see
// curl_on_demand.cc for why one pointer-sized read is exact.
CURLcode curl_easy_setopt(CURL* handle, CURLoption option, ...);
CURLcode curl_easy_getinfo(CURL* handle, CURLINFO info, ...);
CURLM* curl_multi_init(void);
CURLMcode curl_multi_cleanup(CURLM* multi);
CURLMcode curl_multi_add_handle(CURLM* multi, CURL* easy);
CURLMcode curl_multi_remove_handle(CURLM* multi, CURL* easy);
CURLMcode curl_multi_perform(CURLM* multi, int* running_handles);
CURLMcode curl_multi_fdset(CURLM* multi, fd_set* read_fd_set,
                           fd_set* write_fd_set, fd_set* exc_fd_set,
                           int* max_fd);
CURLMcode curl_multi_timeout(CURLM* multi, long* milliseconds);
CURLMsg* curl_multi_info_read(CURLM* multi, int* msgs_in_queue);
curl_slist* curl_slist_append(curl_slist* list, const char* string);
void curl_slist_free_all(curl_slist* list);

}  // extern "C"

namespace biimaps::curl_on_demand {

// The libcurl that Debian's libxerces-c-3.2.so is linked with (its NEEDED
// entry), so the network accessor gets the same library either way.
inline constexpr const char kCurlSoname[] = "libcurl-gnutls.so.4";

// The real functions, resolved from one loaded libcurl.
struct CurlFunctions;

// One lazily loaded libcurl. The functions above use the process's one
// (for kCurlSoname); tests make their own to see a library that is absent.
class CurlLoader {
 public:
  explicit CurlLoader(std::string soname);
  ~CurlLoader();  // never unloads: curl may hold threads and handlers
  CurlLoader(const CurlLoader&) = delete;
  CurlLoader& operator=(const CurlLoader&) = delete;

  // curl_global_init before the load: recorded, replayed by Get().
  // After it: forwarded.
  CURLcode GlobalInit(long flags);
  // Forwarded if loaded; else takes back one recorded GlobalInit.
  void GlobalCleanup();
  // The real functions, loading the library on the first call; nullptr
  // if it cannot be loaded or its global init failed (error() says why).
  [[nodiscard]] const CurlFunctions* Get();
  // Whether Get() has loaded the library (without loading it).
  [[nodiscard]] bool loaded() const;
  // Why Get() returned nullptr; empty otherwise.
  [[nodiscard]] std::string error() const;

 private:
  void Load();

  const std::string soname_;
  std::once_flag once_;
  mutable std::mutex mutex_;  // guards everything below but functions_
  int recorded_inits_ = 0;    // curl_global_init calls before the load
  long recorded_flags_ = 0;   // their flags, OR-ed
  std::unique_ptr<CurlFunctions> table_;
  std::string error_;
  std::atomic<const CurlFunctions*> functions_{nullptr};  // set once loaded
};

// The process's loader, for kCurlSoname.
CurlLoader& ProcessCurl();

}  // namespace biimaps::curl_on_demand

#endif  // BIIMAPS_COMPILER_CURL_ON_DEMAND_H_
