#pragma once
// Every file quadwalk writes (trial files, summaries, figures, provenance, generated trials) is
// written through OutputFile: a temporary created exclusively (O_CREAT|O_EXCL|O_NOFOLLOW) under
// an unpredictable name in the target's own folder, so it is never a file or link someone
// planted; every write and the close checked, the OS reason ("No space left on device") in the
// message; then renamed onto the target. The rename replaces a link at the target's name, never
// the file it points to. A temporary not committed is removed by the destructor (an exception,
// an interrupt); one left by a killed process is removed by remove_stale_temporaries.

#include <sys/types.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace quadwalk {

// An output that could not be written or placed: names the file and the OS reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  // Creates the temporary beside `target`; OutputError when it cannot.
  explicit OutputFile(std::filesystem::path target);
  ~OutputFile();  // removes the temporary unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view bytes);  // all of it, or OutputError
  void commit();                       // close (checked), then rename onto the target

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }

 private:
  [[noreturn]] void fail(const std::string& what, int error);
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

// The whole of `bytes` to `target` through an OutputFile.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

// A temporary's name for `file_name`: "<file_name>.tmp-<host>-<pid>-<16 random hex digits>".
// Host and pid let a later run tell a dead writer's leftovers from a live run's (shards on a
// shared file system); the random part makes the name impossible to plant in advance.
std::string temporary_name(const std::string& file_name);

// Removes the temporaries in `dir` left by dead processes of this host (a run killed
// mid-write); a zombie (exited, not yet reaped) counts as dead, a live writer's stay.
void remove_stale_temporaries(const std::filesystem::path& dir);
// True while `pid` runs on this host (false when it is gone or a zombie).
bool process_alive(pid_t pid);

// `root`/`name`, created if absent, as a folder to write into. OutputError when it is a
// symbolic link that leads outside `root` (its files would land elsewhere) or not a folder.
std::filesystem::path output_folder(const std::filesystem::path& root, const std::string& name);

}  // namespace quadwalk
