// SPDX-License-Identifier: Apache-2.0
// libcurl on demand (compiler/curl_on_demand.h), in a build with
// BIIMAPS_STATIC_XERCES: xerces initializes and validates without
// libcurl in the process, and the curl functions it names load the real
// libcurl when called and work through it. The first test must see a
// process that has not loaded libcurl yet: CTest runs each test in a
// process of its own; run by hand, this file's order (first test first)
// gives the same.
#include "compiler/curl_on_demand.h"

#include <dlfcn.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/select.h>

#include <atomic>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "compiler/xerces_reader.h"
#include "tests/test_files.h"

namespace biimaps {
namespace {

using curl_on_demand::CurlLoader;
using curl_on_demand::kCurlSoname;
using curl_on_demand::ProcessCurl;
using ::testing::HasSubstr;
using ::testing::Not;

// curl.h's values (curl never renumbers them).
constexpr long kCurlGlobalAll = 3;  // CURL_GLOBAL_SSL | CURL_GLOBAL_WIN32
constexpr CURLoption kOptWriteData = static_cast<CURLoption>(10001);
constexpr CURLoption kOptUrl = static_cast<CURLoption>(10002);
constexpr CURLoption kOptHttpHeader = static_cast<CURLoption>(10023);
constexpr CURLoption kOptWriteFunction = static_cast<CURLoption>(20011);
constexpr CURLoption kOptMaxFileSizeLarge = static_cast<CURLoption>(30117);
constexpr CURLoption kOptFollowLocation = static_cast<CURLoption>(52);
constexpr CURLINFO kInfoEffectiveUrl = static_cast<CURLINFO>(0x100000 + 1);
constexpr CURLINFO kInfoResponseCode = static_cast<CURLINFO>(0x200000 + 2);
constexpr CURLINFO kInfoSizeDownloadT = static_cast<CURLINFO>(0x600000 + 8);
constexpr int kMsgDone = 1;  // CURLMSG_DONE
// curl.h's CURLMsg.
struct CurlMessage {
  int msg;
  CURL* easy_handle;
  union {
    void* whatever;
    CURLcode result;
  } data;
};

std::string Maps() {
  std::ifstream in("/proc/self/maps");
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(CurlOnDemandTest, XercesValidatesWithoutLibcurlInTheProcess) {
  if (ProcessCurl().loaded()) {
    GTEST_SKIP() << "an earlier test in this process loaded libcurl; run "
                    "this test alone (CTest does)";
  }
  EnsureXercesInitialized();
  const std::string xsd =
      testing::ReadFile(testing::SourcePath("schema/biimaps.xsd"));
  const std::string plan =
      testing::ReadFile(testing::SourcePath("plans/loch-earn.xml"));
  EXPECT_EQ(ValidateOnly(plan, xsd, 64u << 20, nullptr), SchemaVerdict::kValid);
  // A document that names a remote schema: xerces is never let fetch it.
  std::string remote = plan;
  const size_t root = remote.find("<plan");
  ASSERT_NE(root, std::string::npos);
  remote.insert(root + 5,
                " xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\""
                " xsi:noNamespaceSchemaLocation=\"http://127.0.0.1:9/p.xsd\"");
  (void)ValidateOnly(remote, xsd, 64u << 20, nullptr);
  // NULL handles are answered as curl answers them, without a load.
  EXPECT_EQ(curl_easy_setopt(nullptr, kOptUrl, "file:///dev/null"),
            CURLE_BAD_FUNCTION_ARGUMENT);
  EXPECT_EQ(curl_multi_cleanup(nullptr), CURLM_BAD_HANDLE);
  curl_easy_cleanup(nullptr);
  curl_slist_free_all(nullptr);
  EXPECT_THAT(Maps(), Not(HasSubstr("libcurl")));
  EXPECT_FALSE(ProcessCurl().loaded());
}

size_t Collect(char* data, size_t size, size_t count, void* out) {
  static_cast<std::string*>(out)->append(data, size * count);
  return size * count;
}

// One transfer through the multi interface, the way xerces'
// CurlURLInputStream drives it: perform, wait with fdset and timeout,
// read the done message.
CURLcode RunTransfer(CURLM* multi, CURL* easy) {
  EXPECT_EQ(curl_multi_add_handle(multi, easy), CURLM_OK);
  int running = 1;
  while (running > 0) {
    if (curl_multi_perform(multi, &running) != CURLM_OK) break;
    fd_set read_set, write_set, error_set;
    FD_ZERO(&read_set);
    FD_ZERO(&write_set);
    FD_ZERO(&error_set);
    int max_fd = -1;
    long timeout_ms = -1;
    EXPECT_EQ(
        curl_multi_fdset(multi, &read_set, &write_set, &error_set, &max_fd),
        CURLM_OK);
    EXPECT_EQ(curl_multi_timeout(multi, &timeout_ms), CURLM_OK);
    if (running > 0 && max_fd >= 0) {
      timeval wait{0, 10000};
      select(max_fd + 1, &read_set, &write_set, &error_set, &wait);
    }
  }
  CURLcode result = CURLE_FAILED_INIT;
  int queued = 0;
  while (CURLMsg* m = curl_multi_info_read(multi, &queued)) {
    const auto* message = reinterpret_cast<const CurlMessage*>(m);
    if (message->msg == kMsgDone && message->easy_handle == easy)
      result = message->data.result;
  }
  EXPECT_EQ(curl_multi_remove_handle(multi, easy), CURLM_OK);
  return result;
}

TEST(CurlOnDemandTest, FirstUseLoadsLibcurlAndItWorks) {
  ASSERT_EQ(curl_global_init(kCurlGlobalAll), CURLE_OK);
  CURL* easy = curl_easy_init();
  if (easy == nullptr) {
    void* direct = dlopen(kCurlSoname, RTLD_NOW | RTLD_LOCAL);
    ASSERT_EQ(direct, nullptr)
        << kCurlSoname
        << " loads, but curl_easy_init failed: " << ProcessCurl().error();
    GTEST_SKIP() << kCurlSoname << " is not installed here ("
                 << ProcessCurl().error() << ")";
  }
  EXPECT_TRUE(ProcessCurl().loaded());
  EXPECT_THAT(Maps(), HasSubstr(kCurlSoname));

  // A real file through curl's file:// protocol, with an argument of each
  // kind setopt takes: string, pointer, function, long, curl_off_t.
  const std::string path = testing::SourcePath("schema/biimaps.xsd");
  const std::string url = "file://" + path;
  std::string body;
  curl_slist* headers = curl_slist_append(nullptr, "Accept: */*");
  ASSERT_NE(headers, nullptr);
  EXPECT_EQ(curl_easy_setopt(easy, kOptUrl, url.c_str()), CURLE_OK);
  EXPECT_EQ(curl_easy_setopt(easy, kOptWriteFunction, &Collect), CURLE_OK);
  EXPECT_EQ(curl_easy_setopt(easy, kOptWriteData, &body), CURLE_OK);
  EXPECT_EQ(curl_easy_setopt(easy, kOptHttpHeader, headers), CURLE_OK);
  EXPECT_EQ(curl_easy_setopt(easy, kOptFollowLocation, 1L), CURLE_OK);
  EXPECT_EQ(curl_easy_setopt(easy, kOptMaxFileSizeLarge,
                             static_cast<int64_t>(64) << 20),
            CURLE_OK);
  CURLM* multi = curl_multi_init();
  ASSERT_NE(multi, nullptr);
  EXPECT_EQ(RunTransfer(multi, easy), CURLE_OK);
  EXPECT_EQ(body, testing::ReadFile(path));

  char* effective = nullptr;
  long code = -1;
  int64_t downloaded = -1;
  EXPECT_EQ(curl_easy_getinfo(easy, kInfoEffectiveUrl, &effective), CURLE_OK);
  EXPECT_EQ(curl_easy_getinfo(easy, kInfoResponseCode, &code), CURLE_OK);
  EXPECT_EQ(curl_easy_getinfo(easy, kInfoSizeDownloadT, &downloaded), CURLE_OK);
  ASSERT_NE(effective, nullptr);
  EXPECT_EQ(std::string(effective), url);
  EXPECT_EQ(code, 0);  // file:// has no response code
  EXPECT_EQ(downloaded, static_cast<int64_t>(body.size()));

  EXPECT_EQ(curl_multi_cleanup(multi), CURLM_OK);
  curl_easy_cleanup(easy);
  curl_slist_free_all(headers);
  curl_global_cleanup();
}

TEST(CurlOnDemandTest, AnAbsentLibraryFailsAsCurlDocuments) {
  CurlLoader absent("libbiimaps-no-such-curl.so.4");
  EXPECT_EQ(absent.GlobalInit(kCurlGlobalAll), CURLE_OK);  // recorded only
  EXPECT_FALSE(absent.loaded());
  EXPECT_EQ(absent.Get(), nullptr);
  EXPECT_FALSE(absent.loaded());
  EXPECT_THAT(absent.error(),
              HasSubstr("cannot load libbiimaps-no-such-curl.so.4"));
  // Once failed, always failed; the recorded init is taken back quietly.
  EXPECT_EQ(absent.Get(), nullptr);
  EXPECT_EQ(absent.GlobalInit(kCurlGlobalAll), CURLE_FAILED_INIT);
  absent.GlobalCleanup();
}

}  // namespace
}  // namespace biimaps
