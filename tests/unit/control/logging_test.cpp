#include "control/util/logging.h"

#include <gtest/gtest.h>

namespace hatchlight::util {
namespace {

TEST(JournalStream, NamesTheFileByDeviceAndInode) {
  EXPECT_TRUE(journal_stream_is("8:1234", 8, 1234));
  EXPECT_TRUE(journal_stream_is("2049:18446744073709551", 2049, 18446744073709551ULL));
  EXPECT_FALSE(journal_stream_is("8:1234", 8, 1235));
  EXPECT_FALSE(journal_stream_is("9:1234", 8, 1234));
}

TEST(JournalStream, MalformedValuesNameNothing) {
  for (const char* value :
       {"", ":", "8:", ":1234", "8", "8:1234x", "x8:1234", "8;1234", "-8:1234", "8:1234:5"}) {
    EXPECT_FALSE(journal_stream_is(value, 8, 1234)) << value;
  }
}

TEST(SyslogPriority, FollowsSyslogNumbering) {
  EXPECT_EQ(syslog_priority(spdlog::level::critical), 2);
  EXPECT_EQ(syslog_priority(spdlog::level::err), 3);
  EXPECT_EQ(syslog_priority(spdlog::level::warn), 4);
  EXPECT_EQ(syslog_priority(spdlog::level::info), 6);
  EXPECT_EQ(syslog_priority(spdlog::level::debug), 7);
  EXPECT_EQ(syslog_priority(spdlog::level::trace), 7);
}

}  // namespace
}  // namespace hatchlight::util
