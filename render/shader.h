#pragma once
// A linked GLSL program built from embedded source. Compile and link logs go into the
// exception message, so a driver complaint reaches the user verbatim.
#include <string>

namespace overtop::render {

class ShaderProgram {
 public:
  /// Compile and link; throws std::runtime_error naming the program and quoting the info log.
  ShaderProgram(const std::string& name, const char* vertex_source, const char* fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  int uniform(const char* name) const;  ///< location, -1 if absent
  unsigned id() const { return program_; }

 private:
  unsigned program_ = 0;
};

}  // namespace overtop::render
