// A fuzz driver for builds without libFuzzer (g++ has none): it calls a target's
// LLVMFuzzerTestOneInput, first on every file of its corpus, then on random mutations of
// them for a given time. No coverage guides it, so it finds what byte flips, truncations,
// insertions, dictionary tokens and splices of the seeds reach; clang's -fsanitize=fuzzer
// links the same targets to libFuzzer instead (tests/fuzz/README.md).
//
//   fuzz_NAME [--seconds S] [--seed N] [--max-len BYTES] [--timeout S] [--dict FILE]
//             [--crash-dir DIR] CORPUS...
//
// CORPUS: files and folders (read recursively, in name order). An input that crashes, trips
// a sanitizer, escapes with an exception or runs past --timeout is written to
// DIR/crash-<hash> (or timeout-<hash>) before the process dies; passed as CORPUS it replays.
#include <fcntl.h>
#include <signal.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);
extern "C" __attribute__((weak)) std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                                                     std::size_t max_size, unsigned int seed);

namespace {
namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

// What a dying process writes out: the input it was running. Plain globals, as signal
// handlers read them.
const std::uint8_t* g_input = nullptr;
std::size_t g_input_size = 0;
char g_crash_dir[4096] = ".";
volatile sig_atomic_t g_saved = 0;

void say(const char* text) { [[maybe_unused]] auto n = write(STDERR_FILENO, text, std::strlen(text)); }

// Async-signal-safe: only write(2) and open(2).
void save_input(const char* prefix) {
  if (g_saved || !g_input) return;
  g_saved = 1;
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < g_input_size; ++i) h = (h ^ g_input[i]) * 0x100000001b3ULL;
  char path[sizeof g_crash_dir + 64];
  std::size_t n = 0;
  for (const char* s = g_crash_dir; *s && n < sizeof g_crash_dir; ++s) path[n++] = *s;
  path[n++] = '/';
  for (const char* s = prefix; *s; ++s) path[n++] = *s;
  for (int shift = 60; shift >= 0; shift -= 4) path[n++] = "0123456789abcdef"[(h >> shift) & 15];
  path[n] = '\0';
  const int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    say("\nfuzz: could not save the failing input to ");
    say(path);
    say("\n");
    return;
  }
  for (std::size_t done = 0; done < g_input_size;) {
    const ssize_t w = write(fd, g_input + done, g_input_size - done);
    if (w <= 0) break;
    done += static_cast<std::size_t>(w);
  }
  close(fd);
  say("\nfuzz: the failing input is saved in ");
  say(path);
  say(": give it as the corpus to replay it, and keep it under regressions/ once fixed\n");
}

#if defined(__SANITIZE_ADDRESS__)
void on_death() { save_input("crash-"); }
#endif

void on_signal(int sig) {
  save_input("crash-");
  ::signal(sig, SIG_DFL);
  raise(sig);
}

void on_timeout(int) {
  say("\nfuzz: one input ran past --timeout (a hang, or work that grows without bound)\n");
  save_input("timeout-");
  _exit(70);
}

struct Options {
  double seconds = 0;
  std::uint64_t seed = 1;
  std::size_t max_len = 0;  // 0: twice the largest corpus file, at least 4 KiB
  int timeout = 20;
  fs::path dict;
  std::vector<fs::path> corpus;
};

[[noreturn]] void usage(const char* program, const std::string& problem) {
  std::cerr << program << ": " << problem << "\nusage: " << program
            << " [--seconds S] [--seed N] [--max-len BYTES] [--timeout S] [--dict FILE] [--crash-dir DIR] "
               "CORPUS...\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(argv[0], arg + " needs a value");
      return argv[++i];
    };
    try {
      if (arg == "--seconds") o.seconds = std::stod(value());
      else if (arg == "--seed") o.seed = std::stoull(value());
      else if (arg == "--max-len") o.max_len = std::stoull(value());
      else if (arg == "--timeout") o.timeout = std::stoi(value());
      else if (arg == "--dict") o.dict = value();
      else if (arg == "--crash-dir") {
        const std::string dir = value();
        if (dir.size() >= sizeof g_crash_dir) usage(argv[0], "--crash-dir is too long");
        std::strcpy(g_crash_dir, dir.c_str());
      } else if (arg.starts_with("-")) usage(argv[0], "unknown option " + arg);
      else o.corpus.emplace_back(arg);
    } catch (const std::logic_error&) {
      usage(argv[0], arg + " takes a number");
    }
  }
  if (o.corpus.empty()) usage(argv[0], "no corpus given");
  return o;
}

Bytes read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<fs::path> corpus_files(const std::vector<fs::path>& args) {
  std::vector<fs::path> files;
  for (const auto& arg : args) {
    if (fs::is_directory(arg)) {
      std::vector<fs::path> in_dir;
      for (const auto& entry : fs::recursive_directory_iterator(arg)) {
        if (entry.is_regular_file()) in_dir.push_back(entry.path());
      }
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::is_regular_file(arg)) {
      files.push_back(arg);
    } else {
      std::cerr << "fuzz: corpus " << arg << " is neither a file nor a folder\n";
      std::exit(2);
    }
  }
  return files;
}

// libFuzzer's dictionary format: one token a line, `"text"` or `name="text"`, with \\, \"
// and \xNN escapes; # starts a comment.
std::vector<Bytes> read_dict(const fs::path& file) {
  std::ifstream in(file);
  if (!in) {
    std::cerr << "fuzz: cannot read the dictionary " << file << "\n";
    std::exit(2);
  }
  std::vector<Bytes> tokens;
  for (std::string line; std::getline(in, line);) {
    const auto open = line.find('"');
    const auto close = line.rfind('"');
    if (line.empty() || line[0] == '#' || open == std::string::npos || close <= open) continue;
    Bytes token;
    for (std::size_t i = open + 1; i < close; ++i) {
      if (line[i] == '\\' && i + 1 < close) {
        ++i;
        if (line[i] == 'x' && i + 2 < close) {
          token.push_back(static_cast<std::uint8_t>(std::stoi(line.substr(i + 1, 2), nullptr, 16)));
          i += 2;
          continue;
        }
      }
      token.push_back(static_cast<std::uint8_t>(line[i]));
    }
    if (!token.empty()) tokens.push_back(token);
  }
  return tokens;
}

class Mutator {
 public:
  Mutator(std::uint64_t seed, const std::vector<Bytes>& corpus, std::vector<Bytes> dict)
      : rng_(seed), corpus_(corpus), dict_(std::move(dict)) {}

  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  unsigned int next_seed() { return static_cast<unsigned int>(rng_()); }

  // One random change of `b`, kept within max_len.
  void mutate(Bytes& b, std::size_t max_len) {
    static constexpr std::uint64_t kInteresting[] = {0, 1, 2, 0x7f, 0x80, 0xff, 0x7fff, 0xffff, 0x7fffffff,
                                                     0x80000000, 0xffffffff, 0x7fffffffffffffff,
                                                     0x8000000000000000, 0xffffffffffffffff};
    switch (below(b.empty() ? 1 : 10)) {
      case 0: {  // insert random bytes, or a dictionary token
        Bytes piece;
        if (!dict_.empty() && below(3) != 0) piece = dict_[below(dict_.size())];
        else piece.resize(1 + below(8), static_cast<std::uint8_t>(rng_()));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(below(b.size() + 1)), piece.begin(), piece.end());
        break;
      }
      case 1: b[below(b.size())] ^= static_cast<std::uint8_t>(1u << below(8)); break;
      case 2: b[below(b.size())] = static_cast<std::uint8_t>(rng_()); break;
      case 3: {  // an integer at the edge of its range, 1, 2, 4 or 8 bytes little-endian
        const std::size_t width = std::size_t{1} << below(4);
        if (b.size() < width) break;
        const std::uint64_t v = kInteresting[below(std::size(kInteresting))];
        std::memcpy(b.data() + below(b.size() - width + 1), &v, width);
        break;
      }
      case 4: {  // erase a run
        const std::size_t at = below(b.size()), n = 1 + below(std::min<std::size_t>(b.size() - at, 64));
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
        break;
      }
      case 5: b.resize(below(b.size())); break;  // truncate
      case 6: {  // repeat a run in place: deeper nesting, longer lists
        const std::size_t at = below(b.size()), n = 1 + below(std::min<std::size_t>(b.size() - at, 64));
        const Bytes run(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
        for (std::size_t k = 1 + below(8); k > 0; --k) {
          b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), run.begin(), run.end());
        }
        break;
      }
      case 7: {  // overwrite with a dictionary token
        if (dict_.empty()) break;
        const Bytes& t = dict_[below(dict_.size())];
        const std::size_t at = below(b.size());
        for (std::size_t i = 0; i < t.size(); ++i) {
          if (at + i < b.size()) b[at + i] = t[i];
          else b.push_back(t[i]);
        }
        break;
      }
      case 8: {  // splice: this input's head, another corpus file's tail
        const Bytes& other = corpus_[below(corpus_.size())];
        const std::size_t head = below(b.size() + 1), tail = below(other.size() + 1);
        b.resize(head);
        b.insert(b.end(), other.begin() + static_cast<std::ptrdiff_t>(tail), other.end());
        break;
      }
      default: {  // copy a run from elsewhere in the input over another place
        const std::size_t from = below(b.size()), to = below(b.size());
        const std::size_t n = 1 + below(std::min<std::size_t>(b.size() - std::max(from, to), 64));
        std::memmove(b.data() + to, b.data() + from, n);
        break;
      }
    }
    if (b.size() > max_len) b.resize(max_len);
  }

 private:
  std::mt19937_64 rng_;
  const std::vector<Bytes>& corpus_;
  std::vector<Bytes> dict_;
};

Mutator* g_mutator = nullptr;

void run_one(const Bytes& input) {
  g_input = input.data();
  g_input_size = input.size();
  LLVMFuzzerTestOneInput(input.data(), input.size());
  g_input = nullptr;
}

}  // namespace

// libFuzzer's default mutation, for a target's LLVMFuzzerCustomMutator to fall back on.
extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size) {
  Bytes b(data, data + size);
  g_mutator->mutate(b, max_size);
  std::copy(b.begin(), b.end(), data);
  return b.size();
}

int main(int argc, char** argv) {
  const char* program = argv[0];
  const Options options = parse(argc, argv);
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  if (!fs::is_directory(g_crash_dir)) usage(program, std::string("--crash-dir ") + g_crash_dir + " is not a folder");

#if defined(__SANITIZE_ADDRESS__)
  // ASan reports SIGSEGV, SIGBUS and SIGFPE with a stack trace, then calls this.
  __sanitizer_set_death_callback(on_death);
  for (int s : {SIGABRT, SIGILL}) ::signal(s, on_signal);
#else
  for (int s : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) ::signal(s, on_signal);
#endif
  ::signal(SIGALRM, on_timeout);
  const itimerval per_input{{0, 0}, {options.timeout, 0}}, off{};

  const std::vector<fs::path> files = corpus_files(options.corpus);
  std::vector<Bytes> corpus;
  std::size_t largest = 0;
  for (const auto& file : files) {
    corpus.push_back(read_file(file));
    largest = std::max(largest, corpus.back().size());
  }
  for (std::size_t i = 0; i < corpus.size(); ++i) {
    setitimer(ITIMER_REAL, &per_input, nullptr);
    run_one(corpus[i]);
    setitimer(ITIMER_REAL, &off, nullptr);
  }
  std::cout << program << ": replayed " << corpus.size() << " corpus files, none failed\n" << std::flush;
  if (options.seconds <= 0 || corpus.empty()) return 0;

  Mutator mutator(options.seed, corpus, options.dict.empty() ? std::vector<Bytes>{} : read_dict(options.dict));
  g_mutator = &mutator;
  const std::size_t max_len = options.max_len ? options.max_len : std::max<std::size_t>(4096, 2 * largest);
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.seconds));
  std::uint64_t runs = 0;
  Bytes input;
  while (Clock::now() < end) {
    input = corpus[mutator.below(corpus.size())];
    if (input.size() > max_len) input.resize(max_len);
    if (LLVMFuzzerCustomMutator) {
      const std::size_t size = input.size();
      input.resize(max_len);
      input.resize(LLVMFuzzerCustomMutator(input.data(), size, max_len, mutator.next_seed()));
    } else {
      // Stacked changes, mostly few: 1 with probability 1/2, 2 with 1/4, ... at most 8.
      for (int k = 0; k < 8; ++k) {
        mutator.mutate(input, max_len);
        if (mutator.below(2) == 0) break;
      }
    }
    setitimer(ITIMER_REAL, &per_input, nullptr);
    run_one(input);
    setitimer(ITIMER_REAL, &off, nullptr);
    ++runs;
  }
  const double took = std::chrono::duration<double>(Clock::now() - start).count();
  std::cout << program << ": " << runs << " mutated inputs in " << took << " s (" << static_cast<long>(runs / took)
            << "/s, --seed " << options.seed << "), none failed\n";
  return 0;
}
