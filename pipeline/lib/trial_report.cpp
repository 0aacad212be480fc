#include "pipeline/lib/trial_report.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace quadwalk {

namespace {

// Each field in order; a count or a length is a uint64, a number its double, a flag one byte.
class Writer {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void number(double v) { raw(&v, sizeof v); }
  void flag(bool v) { out_.push_back(v ? '\1' : '\0'); }
  void text(std::string_view s) {
    u64(s.size());
    out_.append(s);
  }
  void texts(const std::vector<std::string>& v) {
    u64(v.size());
    for (const auto& s : v) text(s);
  }
  std::string take() { return std::move(out_); }

 private:
  void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : in_(bytes) {}
  std::uint64_t u64(const char* what) {
    std::uint64_t v = 0;
    raw(&v, sizeof v, what);
    return v;
  }
  double number(const char* what) {
    double v = 0;
    raw(&v, sizeof v, what);
    return v;
  }
  bool flag(const char* what) {
    char c = 0;
    raw(&c, 1, what);
    return c != '\0';
  }
  std::string text(const char* what) {
    const std::uint64_t n = u64(what);
    need(n, what);
    std::string s(in_.substr(0, n));
    in_.remove_prefix(n);
    return s;
  }
  std::vector<std::string> texts(const char* what) {
    std::vector<std::string> v(count(what));
    for (auto& s : v) s = text(what);
    return v;
  }
  // A count of items that each take at least one byte: more than the bytes left is a
  // malformed report, not a request for that much memory.
  std::size_t count(const char* what) {
    const std::uint64_t n = u64(what);
    need(n, what);
    return static_cast<std::size_t>(n);
  }
  void end() const {
    if (!in_.empty()) {
      throw std::runtime_error("trial report: " + std::to_string(in_.size()) +
                               " bytes after its last field");
    }
  }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > in_.size()) {
      throw std::runtime_error(std::string("trial report: ends inside ") + what);
    }
  }
  void raw(void* p, std::size_t n, const char* what) {
    need(n, what);
    std::memcpy(p, in_.data(), n);
    in_.remove_prefix(n);
  }
  std::string_view in_;
};

}  // namespace

std::string encode_report(const TrialRun& r) {
  Writer w;
  const TrialSummary& s = r.summary;
  w.text(s.dog);
  w.text(s.trial);
  w.text(s.status);
  w.text(s.flags);
  w.u64(s.numbers.size());
  for (const auto& [column, value] : s.numbers) {
    w.text(column);
    w.number(value);
  }
  w.u64(s.texts.size());
  for (const auto& [column, value] : s.texts) {
    w.text(column);
    w.text(value);
  }
  w.text(r.h5_file.native());
  w.flag(r.up_to_date);
  w.texts(r.recomputed);
  w.texts(r.reused);
  w.texts(r.log);
  w.flag(r.uncertainty.has_value());
  if (r.uncertainty) {
    w.text(r.uncertainty->input_hash);
    w.flag(r.uncertainty->processing);
  }
  return w.take();
}

TrialRun decode_report(std::string_view bytes) {
  Reader in(bytes);
  TrialRun r;
  TrialSummary& s = r.summary;
  s.dog = in.text("the dog");
  s.trial = in.text("the trial");
  s.status = in.text("the status");
  s.flags = in.text("the flags");
  for (std::size_t n = in.count("the numbers"); n > 0; --n) {
    std::string column = in.text("a number's column");
    const double value = in.number("a number");
    s.numbers.emplace_hint(s.numbers.end(), std::move(column), value);
  }
  for (std::size_t n = in.count("the texts"); n > 0; --n) {
    std::string column = in.text("a text's column");
    s.texts.emplace_hint(s.texts.end(), std::move(column), in.text("a text"));
  }
  r.h5_file = in.text("the trial file");
  r.up_to_date = in.flag("up_to_date");
  r.recomputed = in.texts("the recomputed stages");
  r.reused = in.texts("the reused stages");
  r.log = in.texts("the log");
  if (in.flag("the uncertainty stamp")) {
    UncertaintyStamp u;
    u.input_hash = in.text("the uncertainty input hash");
    u.processing = in.flag("the uncertainty processing flag");
    r.uncertainty = std::move(u);
  }
  in.end();
  return r;
}

}  // namespace quadwalk
