#pragma once
// The wire: a task's input or result as bytes, bit for bit, to cross into or out of a worker process.
//
// A codec is a type with one field list that serves both directions:
//
//   struct PointCodec {
//     template <class IO, class P>        // P: const Point (encoding) or Point (decoding)
//     static void fields(IO& io, P& p) { io.raw(p.x); io.raw(p.status); io.str(p.name); io.vec(p.samples); }
//   };
//   std::string bytes = wire::encode<PointCodec>(point);
//   Point back = wire::decode<PointCodec, Point>(bytes);
//
// One list instead of a writer and a reader kept in step by hand: a field added to one direction is in the
// other. io is a wire::Writer (it reads the fields) or a wire::Reader (it fills them). raw() is for trivially
// copyable fields (doubles travel as their bytes, so a result decoded equals the one encoded bit for bit; the
// two ends are the same build on the same machine, never a file). A nested codec: io.with<Codec>(x); a list of
// non-trivial elements: io.list<Codec>(v).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace seahop::wire {

class Writer {
 public:
  template <class T>
  void raw(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "raw(): a trivially copyable field");
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(const std::string& s) {
    raw(static_cast<uint64_t>(s.size()));
    out_.append(s);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable<T>::value, "vec(): trivially copyable elements (else list<Codec>)");
    raw(static_cast<uint64_t>(v.size()));
    if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
  }
  void strings(const std::vector<std::string>& v) {
    raw(static_cast<uint64_t>(v.size()));
    for (const std::string& s : v) str(s);
  }
  template <class Codec, class T>
  void with(const T& x) {
    Codec::fields(*this, x);
  }
  template <class Codec, class T>
  void list(const std::vector<T>& v) {
    raw(static_cast<uint64_t>(v.size()));
    for (const T& x : v) Codec::fields(*this, x);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <class T>
  void raw(T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "raw(): a trivially copyable field");
    need(sizeof v);
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
  }
  void str(std::string& s) {
    const uint64_t n = count(1);
    s.assign(in_.data() + at_, n);
    at_ += n;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable<T>::value, "vec(): trivially copyable elements (else list<Codec>)");
    const uint64_t n = count(sizeof(T));
    v.resize(n);
    if (n) std::memcpy(v.data(), in_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  void strings(std::vector<std::string>& v) {
    v.resize(count(sizeof(uint64_t)));
    for (std::string& s : v) str(s);
  }
  template <class Codec, class T>
  void with(T& x) {
    Codec::fields(*this, x);
  }
  template <class Codec, class T>
  void list(std::vector<T>& v) {
    v.resize(count(1));
    for (T& x : v) Codec::fields(*this, x);
  }
  bool at_end() const { return at_ == in_.size(); }

 private:
  // A length read from the bytes, checked against what is left (each element takes at least min_bytes), so a
  // damaged message is an error, not a huge allocation.
  uint64_t count(uint64_t min_bytes) {
    uint64_t n;
    raw(n);
    if (n > (in_.size() - at_) / min_bytes) throw std::runtime_error("wire: truncated message");
    return n;
  }
  void need(uint64_t bytes) const {
    if (bytes > in_.size() - at_) throw std::runtime_error("wire: truncated message");
  }
  const std::string& in_;
  size_t at_ = 0;
};

template <class Codec, class T>
std::string encode(const T& x) {
  Writer w;
  Codec::fields(w, x);
  return w.take();
}

// Throws std::runtime_error when the bytes end early or go on after the last field.
template <class Codec, class T>
T decode(const std::string& bytes) {
  Reader r(bytes);
  T x{};
  Codec::fields(r, x);
  if (!r.at_end()) throw std::runtime_error("wire: bytes left after the last field");
  return x;
}

}  // namespace seahop::wire
