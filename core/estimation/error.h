#pragma once

#include <cstddef>
#include <string>

#include <tl/expected.hpp>

namespace passo {

// What went wrong with an input, and where: the one error type of parsing, I/O and calibration.
// Every message a user sees is one line that names the file and, when known, the line and column.
struct Error {
  std::string message;
  std::string file;        // empty when the input was not a file
  std::size_t line = 0;    // 1-based; 0 when not about a line
  std::size_t column = 0;  // 1-based; 0 when not about a column

  // "walk.csv:12:4: not a number: 'abc'"
  [[nodiscard]] std::string describe() const;
};

template <class T>
using Result = tl::expected<T, Error>;

inline tl::unexpected<Error> fail(std::string message, std::string file = {}, std::size_t line = 0,
                                  std::size_t column = 0) {
  return tl::unexpected<Error>(Error{std::move(message), std::move(file), line, column});
}

}  // namespace passo
