#include "runout/common/output/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace runout::common::output {

std::string temporary_path(const std::string& path) { return path + ".tmp"; }

void commit_temporary_file(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write '" + path + "': renaming '" + temporary +
                             "' failed: " + reason);
  }
}

void write_text_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = temporary_path(path);
  {
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream) {
      throw std::runtime_error("cannot write '" + path + "': cannot open '" + temporary +
                               "': " + std::strerror(errno));
    }
    stream.write(text.data(), static_cast<std::streamsize>(text.size()));
    stream.close();
    if (!stream) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write '" + path + "': writing '" + temporary + "' failed");
    }
  }
  commit_temporary_file(temporary, path);
}

}  // namespace runout::common::output
