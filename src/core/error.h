// Errors of paprsek. Inside the library everything throws; only apps/ catches, prints one line and
// exits non-zero. Each message starts with its subsystem ("scene: ", "png: ", "EGL: ", ...).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace paprsek {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// A location inside a text file, 1-based; line 0 means "the file as a whole". The file name is
// shared: a parsed scene holds a location for every value, and they all name one file.
struct SourceLoc {
    std::shared_ptr<const std::string> file;
    int line = 0;
    int column = 0;
    SourceLoc() = default;
    SourceLoc(std::shared_ptr<const std::string> f, int l, int c)
        : file(std::move(f)), line(l), column(c) {}
    SourceLoc(const std::string& f, int l, int c)
        : file(std::make_shared<const std::string>(f)), line(l), column(c) {}
    std::string str() const {
        std::string name = file ? *file : std::string();
        if (line <= 0) return name;
        return name + ":" + std::to_string(line) + ":" + std::to_string(column);
    }
};

// An error in a scene file: "file:line:column: scene: message".
class SceneError : public Error {
  public:
    SceneError(const SourceLoc& loc, const std::string& message)
        : Error(loc.str() + ": scene: " + message), loc_(loc), message_(message) {}
    const SourceLoc& loc() const { return loc_; }
    const std::string& message() const { return message_; }

  private:
    SourceLoc loc_;
    std::string message_;
};

}  // namespace paprsek
