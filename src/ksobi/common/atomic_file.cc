#include "ksobi/common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

#include "ksobi/common/error.h"

namespace ksobi {

void WriteFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw InputError(path, 0, "cannot write");
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) {
      ::close(fd);
      throw InputError(path, 0, "write error");
    }
    done += static_cast<size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) throw InputError(path, 0, "cannot flush to disk");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(path, 0, "cannot rename the temporary file");
}

}  // namespace ksobi
