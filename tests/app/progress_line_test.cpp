// The progress line: drawn on a terminal only (a pseudo-terminal here), never into a pipe or
// file, not before its delay, and erased when done.

#include "app/progress_line.h"

#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <fcntl.h>
#include <termios.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace balance::app {
namespace {
namespace BALANCE_UNITY_ID {

// What was written to the terminal's other end so far.
std::string drain(int master) {
  std::string out;
  char buf[512];
  ssize_t n = 0;
  while ((n = ::read(master, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  return out;
}

struct Pty {
  int master = -1, slave = -1;
  Pty() {
    EXPECT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0) << std::strerror(errno);
    struct termios t {};
    ::tcgetattr(slave, &t);
    ::cfmakeraw(&t);  // no \n -> \r\n translation
    ::tcsetattr(slave, TCSANOW, &t);
    ::fcntl(master, F_SETFL, O_NONBLOCK);
  }
  ~Pty() {
    ::close(master);
    ::close(slave);
  }
};

TEST(ProgressLine, OnATerminalItShowsThePercentageAndErasesItself) {
  Pty pty;
  {
    ProgressLine p("balancelab export", "samples", pty.slave, std::chrono::milliseconds(0));
    ASSERT_TRUE(p.enabled());
    p.update(420000, 1000000);
    const std::string shown = drain(pty.master);
    EXPECT_EQ(shown.substr(0, 1), "\r");
    EXPECT_NE(shown.find("balancelab export: 42% (420,000 of 1,000,000 samples)"),
              std::string::npos)
        << shown;
    p.update(430000, 1000000);  // within kRedraw of the last: not redrawn
    EXPECT_EQ(drain(pty.master), "");
    p.finish();
    const std::string erased = drain(pty.master);
    EXPECT_EQ(erased, "\r" + std::string(shown.size() - 1, ' ') + "\r");
  }
  EXPECT_EQ(drain(pty.master), "") << "finished once";
}

TEST(ProgressLine, NothingBeforeItsDelayNorIntoAPipe) {
  Pty pty;
  ProgressLine late("x", "samples", pty.slave, std::chrono::hours(1));
  late.update(1, 2);
  late.finish();
  EXPECT_EQ(drain(pty.master), "");

  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ProgressLine piped("x", "samples", fds[1], std::chrono::milliseconds(0));
  EXPECT_FALSE(piped.enabled());
  piped.update(1, 2);
  piped.finish();
  ::close(fds[1]);
  char c;
  EXPECT_EQ(::read(fds[0], &c, 1), 0) << "a pipe gets nothing";
  ::close(fds[0]);
}

TEST(ProgressLine, CountsAreGroupedByThousands) {
  EXPECT_EQ(groupedCount(0), "0");
  EXPECT_EQ(groupedCount(999), "999");
  EXPECT_EQ(groupedCount(1000), "1,000");
  EXPECT_EQ(groupedCount(1234567), "1,234,567");
  EXPECT_EQ(groupedCount(-45000), "-45,000");
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::app
