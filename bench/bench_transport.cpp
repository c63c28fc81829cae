// What the kernel charges for one message of roscpp's TCP transport on this machine
// (scripts/benchmark_exchange.sh, BENCHMARKS.md, issue 7). No ROS: the system calls that
// roscpp 1.15 makes for each message, one by one (seen with strace on the suite's nodes):
//   publish:   epoll_ctl (enable EPOLLOUT) + a 1-byte write to the poll set's signal pipe;
//   poll loop: epoll_wait, the pipe drained a byte at a time, send(), epoll_ctl (disable
//              EPOLLOUT) + another signal write, and its read on the next loop;
//   receive:   recv of the 4-byte length, recv of the body, a recv that answers EAGAIN.
// And what a hop adds to those: waking the other side's thread.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace {

/// A connected loopback TCP pair with TCP_NODELAY, both ends non-blocking (as roscpp's).
struct TcpPair {
  int client = -1, server = -1;
  TcpPair() {
    const int listener = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (listener < 0 || bind(listener, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || listen(listener, 1) != 0 ||
        getsockname(listener, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      std::abort();
    client = socket(AF_INET, SOCK_STREAM, 0);
    if (connect(client, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) std::abort();
    server = accept(listener, nullptr, nullptr);
    close(listener);
    const int one = 1;
    for (int fd : {client, server}) {
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
    }
  }
  ~TcpPair() {
    close(client);
    close(server);
  }
};

/// An epoll set that waits for `fd` to be readable.
int epollOnReadable(int fd) {
  const int ep = epoll_create1(0);
  epoll_event e{};
  e.events = EPOLLIN;
  e.data.fd = fd;
  if (ep < 0 || epoll_ctl(ep, EPOLL_CTL_ADD, fd, &e) != 0) std::abort();
  return ep;
}

/// The cheapest system call: the floor of every other.
void BM_NullSyscall(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(syscall(SYS_getppid));
}
BENCHMARK(BM_NullSyscall);

/// One epoll_ctl(EPOLL_CTL_MOD): roscpp makes two per message sent (enable, then disable EPOLLOUT).
void BM_EpollCtlMod(benchmark::State& state) {
  TcpPair p;
  const int ep = epollOnReadable(p.client);
  epoll_event e{};
  e.data.fd = p.client;
  bool out = false;
  for (auto _ : state) {
    out = !out;
    e.events = out ? (EPOLLIN | EPOLLOUT) : EPOLLIN;
    benchmark::DoNotOptimize(epoll_ctl(ep, EPOLL_CTL_MOD, p.client, &e));
  }
  close(ep);
}
BENCHMARK(BM_EpollCtlMod);

/// A 1-byte write to a pipe and its read: roscpp's PollSet::signal() and the poll thread's
/// drain of it; two of each per message sent.
void BM_PipeSignal(benchmark::State& state) {
  int fd[2];
  if (pipe2(fd, O_NONBLOCK) != 0) std::abort();
  char b = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(write(fd[1], &b, 1));
    benchmark::DoNotOptimize(read(fd[0], &b, 1));
  }
  close(fd[0]);
  close(fd[1]);
}
BENCHMARK(BM_PipeSignal);

/// A 100-byte message sent on loopback TCP and received as roscpp does (length, body, EAGAIN),
/// on one thread: the transfer's own cost, without waking anyone.
void BM_LoopbackTcpMessage(benchmark::State& state) {
  TcpPair p;
  std::array<char, 104> msg{};
  msg[0] = 100;  // little-endian length prefix, as TCPROS
  std::array<char, 128> in{};
  for (auto _ : state) {
    if (send(p.client, msg.data(), msg.size(), 0) != static_cast<ssize_t>(msg.size())) std::abort();
    while (recv(p.server, in.data(), 4, 0) != 4) {
    }
    while (recv(p.server, in.data(), 100, 0) != 100) {
    }
    benchmark::DoNotOptimize(recv(p.server, in.data(), 4, 0));  // EAGAIN: nothing more
  }
}
BENCHMARK(BM_LoopbackTcpMessage);

/// Two threads hand a token back and forth through a condition variable: one iteration is two
/// wake-ups of a sleeping thread (futex wake, the scheduler, the futex wait's return).
void BM_ThreadWakeRoundTrip(benchmark::State& state) {
  std::mutex m;
  std::condition_variable cv;
  int turn = 0;  // 0: the benchmark's thread, 1: the partner, 2: stop
  std::thread partner([&] {
    std::unique_lock<std::mutex> lock(m);
    for (;;) {
      cv.wait(lock, [&] { return turn != 0; });
      if (turn == 2) return;
      turn = 0;
      cv.notify_all();
    }
  });
  for (auto _ : state) {
    std::unique_lock<std::mutex> lock(m);
    turn = 1;
    cv.notify_all();
    cv.wait(lock, [&] { return turn == 0; });
  }
  {
    std::lock_guard<std::mutex> lock(m);
    turn = 2;
  }
  cv.notify_all();
  partner.join();
}
BENCHMARK(BM_ThreadWakeRoundTrip)->UseRealTime();

/// A 100-byte message to a thread blocked in epoll_wait on the other end of a loopback TCP
/// connection, and its answer: one iteration is two hops of a lockstep exchange in their
/// barest form (no ROS, no signal pipe, one system call per step where roscpp makes several).
void BM_TcpPingPong(benchmark::State& state) {
  TcpPair p;
  std::thread partner([&] {
    const int ep = epollOnReadable(p.server);
    std::array<char, 128> in{};
    for (;;) {
      epoll_event got{};
      if (epoll_wait(ep, &got, 1, -1) != 1) continue;
      const ssize_t n = recv(p.server, in.data(), in.size(), 0);
      if (n == 0) break;  // closed: the benchmark is over
      if (n > 0 && send(p.server, in.data(), static_cast<size_t>(n), 0) != n) std::abort();
    }
    close(ep);
  });
  const int ep = epollOnReadable(p.client);
  std::array<char, 104> msg{};
  std::array<char, 128> in{};
  for (auto _ : state) {
    if (send(p.client, msg.data(), msg.size(), 0) != static_cast<ssize_t>(msg.size())) std::abort();
    size_t got = 0;
    while (got < msg.size()) {
      epoll_event ev{};
      if (epoll_wait(ep, &ev, 1, -1) != 1) continue;
      const ssize_t n = recv(p.client, in.data(), in.size(), 0);
      if (n > 0) got += static_cast<size_t>(n);
    }
  }
  shutdown(p.client, SHUT_WR);
  partner.join();
  close(ep);
}
BENCHMARK(BM_TcpPingPong)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
