#include "orfield/core/status.hpp"

#include <gtest/gtest.h>

#include "orfield/core/expected.hpp"

namespace orfield::core {
namespace {

TEST(Status, DefaultIsOkAndPrintsOk) {
  Status s;
  EXPECT_TRUE(s.isOk());
  EXPECT_EQ(s.toString(), "OK");
}

TEST(Status, ErrorCarriesCodeMessageAndContext) {
  const Status s = notFound("file x.yaml");
  EXPECT_FALSE(s.isOk());
  EXPECT_EQ(s.toString(), "NotFound: file x.yaml");
  EXPECT_EQ(s.withContext("loading").message(), "loading: file x.yaml");
  EXPECT_TRUE(Status::ok().withContext("ignored").isOk());
}

Status failsWhenNegative(int v) {
  ORFIELD_RETURN_IF_ERROR(v < 0 ? invalidArgument("negative") : Status::ok());
  return {StatusCode::kOutOfRange, "reached the end"};
}

TEST(Status, ReturnIfErrorReturnsTheFirstError) {
  EXPECT_EQ(failsWhenNegative(-1).message(), "negative");
  EXPECT_EQ(failsWhenNegative(1).code(), StatusCode::kOutOfRange);
}

TEST(Expected, HoldsAValueOrAnError) {
  Expected<int> v = 3;
  ASSERT_TRUE(v.hasValue());
  EXPECT_EQ(*v, 3);
  EXPECT_TRUE(v.status().isOk());
  Expected<int> e = invalidArgument("bad");
  EXPECT_FALSE(e.hasValue());
  EXPECT_EQ(e.status().message(), "bad");
}

}  // namespace
}  // namespace orfield::core
