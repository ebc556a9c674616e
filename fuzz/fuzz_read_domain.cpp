// libFuzzer target: the input readers (src/io) and input validation
// (src/domain, detail::validate) on arbitrary bytes.
//
// The first byte picks the file extension (and so the reader), the rest is
// the file's content. The readers' contract (README "Formats", io/formats.hpp):
// any content either reads or throws one of the library's typed errors
// (InputError, UnsupportedError) with the place; a crash, a hang, a sanitizer
// report or any other exception (std::out_of_range, a JSON library error,
// std::bad_alloc from a count nobody checked) is a bug, and libFuzzer reports
// it. What reads is validated as the mesher would (detail::validate), under
// the same contract.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nicemesh/nicemesh.hpp>
#include <string>
#include <vector>

#include "domain/valid_domain.hpp"
#include "io/formats.hpp"

namespace {

// One scratch directory per fuzzing process (the readers take paths).
const std::string& scratch_dir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/nicemesh-fuzz-XXXXXX";
    if (mkdtemp(templ.data()) == nullptr) {
      std::perror("fuzz_read_domain: mkdtemp");
      std::abort();
    }
    return templ;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".poly", ".node", ".json", ".geojson", ".dat", ".msh", ".txt"};
  constexpr std::size_t kFormats = sizeof kExtensions / sizeof kExtensions[0];
  const std::string path = scratch_dir() + "/input" + kExtensions[data[0] % kFormats];
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 1 && std::fwrite(data + 1, 1, size - 1, f) != size - 1) std::abort();
  std::fclose(f);
  try {
    // The first byte's higher values read the boundary alone (--boundary-only).
    const nicemesh::io::ReadOptions options{(data[0] / kFormats) % 2 == 1};
    std::vector<std::string> notes;
    const nicemesh::Domain domain = nicemesh::io::read_domain(path, options, notes);
    (void)nicemesh::detail::validate(domain);
  } catch (const nicemesh::Error&) {
    // A typed error with the place: the contract.
  }
  std::remove(path.c_str());
  return 0;
}
