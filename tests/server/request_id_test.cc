#include "server/request_id.h"

#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

namespace zermelo::server {
namespace {

bool IsHex32(const std::string& id) {
  return id.size() == 32 && id.find_first_not_of("0123456789abcdef") == std::string::npos;
}

TEST(RequestIdTest, TheRule) {
  EXPECT_EQ(RequestIdProblem("3f2a-client_id:7 with spaces"), "");
  EXPECT_EQ(RequestIdProblem(std::string(128, 'a')), "");
  EXPECT_EQ(RequestIdProblem(std::string(129, 'a')), "longer than 128 bytes (got 129)");
  EXPECT_EQ(RequestIdProblem(""), "empty");
  EXPECT_NE(RequestIdProblem("a\nb"), "");
  EXPECT_NE(RequestIdProblem("a\x7f"), "");
  EXPECT_NE(RequestIdProblem("caf\xc3\xa9"), "");  // UTF-8 is not ASCII
}

TEST(RequestIdTest, NewIdsAreHexAndDistinct) {
  std::set<std::string> ids;
  for (int i = 0; i < 1000; ++i) {
    const std::string id = NewRequestId();
    EXPECT_TRUE(IsHex32(id)) << id;
    ids.insert(id);
  }
  EXPECT_EQ(ids.size(), 1000U);
}

TEST(RequestIdTest, TakesTheClientsOrMakesOne) {
  const std::string mine = "client-42";
  const std::string other = "second";
  std::multimap<grpc::string_ref, grpc::string_ref> metadata;
  EXPECT_TRUE(IsHex32(TakeRequestId(metadata).id));
  EXPECT_TRUE(TakeRequestId(metadata).refused.empty());
  metadata.emplace("x-request-id", mine);
  const RequestId kept = TakeRequestId(metadata);
  EXPECT_EQ(kept.id, mine);
  EXPECT_TRUE(kept.refused.empty());

  const std::string long_id(200, 'x');
  std::multimap<grpc::string_ref, grpc::string_ref> bad;
  bad.emplace("x-request-id", long_id);
  const RequestId replaced = TakeRequestId(bad);
  EXPECT_TRUE(IsHex32(replaced.id)) << replaced.id;
  EXPECT_NE(replaced.refused.find("longer than 128 bytes (got 200)"), std::string::npos)
      << replaced.refused;
}

}  // namespace
}  // namespace zermelo::server
