#pragma once
// A flat binary archive of plain values and arrays, for checkpoints: what the writer puts, the
// reader gets back in the same order, bit for bit (the machine's own byte order; a checkpoint is
// read on the kind of machine that wrote it). The reader refuses to read past the end, with the
// archive's name and what it was reading, so a truncated file is a clear error, not a crash.
// "Plain" values are those whose bytes are their value (numbers, Eigen's fixed-size vectors and
// quaternions, structs of numbers without padding): put a padded struct field by field, so that
// no uninitialised byte reaches the file.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "cobeam/core/error.hpp"

namespace cobeam {

class ArchiveWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_destructible_v<T> && !std::is_pointer_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& values) {
    static_assert(std::is_trivially_destructible_v<T> && !std::is_pointer_v<T>);
    put<std::uint64_t>(values.size());
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void put(const std::string& text) {
    put<std::uint64_t>(text.size());
    bytes_.append(text);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ArchiveReader {
 public:
  /// `name` (the file) goes into every error message.
  ArchiveReader(std::string_view bytes, std::string name) : bytes_(bytes), name_(std::move(name)) {}

  template <class T>
  T get(std::string_view what) {
    static_assert(std::is_trivially_destructible_v<T> && !std::is_pointer_v<T>);
    T value;
    std::memcpy(static_cast<void*>(&value), take(sizeof(T), what), sizeof(T));
    return value;
  }
  /// Reads an array into `values`, which must already have the size the model gives it.
  template <class T>
  void get_into(std::vector<T>& values, std::string_view what) {
    const std::vector<T> read = get_vector<T>(what, values.size());
    if (read.size() != values.size())
      fail(what, std::to_string(read.size()) + " values where the model has " + std::to_string(values.size()));
    values = read;
  }
  /// An array of at most `max_size` values (the size the model says it must have, or a bound):
  /// a size field past it is an error, never an allocation.
  template <class T>
  std::vector<T> get_vector(std::string_view what, std::uint64_t max_size) {
    static_assert(std::is_trivially_destructible_v<T> && !std::is_pointer_v<T>);
    const auto n = get<std::uint64_t>(what);
    if (n > max_size) fail(what, "an array of " + std::to_string(n) + " values, more than " + std::to_string(max_size));
    if (n * sizeof(T) > remaining()) fail(what, "the file ends early (truncated)");
    std::vector<T> values(n);
    if (n > 0) std::memcpy(static_cast<void*>(values.data()), take(n * sizeof(T), what), n * sizeof(T));
    return values;
  }
  std::string get_string(std::string_view what, std::uint64_t max_size) {
    const auto n = get<std::uint64_t>(what);
    if (n > max_size) fail(what, "a text of " + std::to_string(n) + " bytes, more than " + std::to_string(max_size));
    return std::string(take(n, what), n);
  }
  std::size_t remaining() const { return bytes_.size() - at_; }
  [[noreturn]] void fail(std::string_view what, const std::string& why) const {
    throw UserError("checkpoint '" + name_ + "': " + std::string(what) + ": " + why);
  }

 private:
  const char* take(std::size_t n, std::string_view what) {
    if (n > remaining()) fail(what, "the file ends early (truncated)");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  std::string_view bytes_;
  std::string name_;
  std::size_t at_ = 0;
};

}  // namespace cobeam
