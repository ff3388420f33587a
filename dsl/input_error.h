#pragma once
// Bad input is reported with the file, the JSON pointer of the offending
// value and what was expected. Only main() catches these.
#include <stdexcept>
#include <string>

namespace f2s {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string pointer, std::string what)
      : std::runtime_error(Format(file, pointer, what)),
        file_(std::move(file)),
        pointer_(std::move(pointer)),
        detail_(std::move(what)) {}

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& detail() const { return detail_; }

 private:
  static std::string Format(const std::string& file, const std::string& pointer,
                            const std::string& what) {
    std::string s = file.empty() ? std::string("<input>") : file;
    s += ": at ";
    s += pointer.empty() ? std::string("/") : pointer;
    s += ": ";
    s += what;
    return s;
  }
  std::string file_, pointer_, detail_;
};

}  // namespace f2s
