#pragma once
// A vector whose first N elements live inside the object: building and copying one of up to N elements
// allocates nothing. For the pieces of an actuator motion (a step class has at most six), which an apex map
// builds for every motion it tries: a heap allocation per map would cost more than a short flight and,
// on threads, serialise on the allocator.
#include <array>
#include <cstddef>
#include <vector>

namespace seahop {

template <class T, std::size_t N>
class InlineVector {
 public:
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  void push_back(const T& v) {
    if (n_ < N) {
      small_[n_] = v;
    } else {
      if (n_ == N) heap_.assign(small_.begin(), small_.end());
      heap_.push_back(v);
    }
    ++n_;
  }
  const T* data() const { return n_ <= N ? small_.data() : heap_.data(); }
  T* data() { return n_ <= N ? small_.data() : heap_.data(); }
  const T* begin() const { return data(); }
  const T* end() const { return data() + n_; }
  const T& operator[](std::size_t i) const { return data()[i]; }
  T& operator[](std::size_t i) { return data()[i]; }
  const T& back() const { return data()[n_ - 1]; }
  T& back() { return data()[n_ - 1]; }

 private:
  std::array<T, N> small_{};
  std::vector<T> heap_;  // all elements, once there are more than N
  std::size_t n_ = 0;
};

}  // namespace seahop
