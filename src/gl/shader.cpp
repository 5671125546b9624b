#include "gl/shader.h"

#include <glad/gl.h>

#include <fstream>
#include <sstream>
#include <string_view>

#include "core/error.h"

namespace paprsek::embedded {
extern const std::string_view id_vert;
extern const std::string_view impostor_vert;
extern const std::string_view impostor_frag;
extern const std::string_view id_frag;
extern const std::string_view blit_vert;
extern const std::string_view blit_frag;
extern const std::string_view grid_vert;
extern const std::string_view grid_frag;
extern const std::string_view overlay_vert;
extern const std::string_view overlay_frag;
}  // namespace paprsek::embedded

namespace paprsek {

std::string shaderSource(const std::string& name, const std::string& overrideDir) {
    if (!overrideDir.empty()) {
        std::string path = overrideDir + "/" + name;
        std::ifstream in(path, std::ios::binary);
        if (!in) throw Error("GL: cannot read shader " + path);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    if (name == "id.vert") return std::string(embedded::id_vert);
    if (name == "id.frag") return std::string(embedded::id_frag);
    if (name == "impostor.vert") return std::string(embedded::impostor_vert);
    if (name == "impostor.frag") return std::string(embedded::impostor_frag);
    if (name == "blit.vert") return std::string(embedded::blit_vert);
    if (name == "blit.frag") return std::string(embedded::blit_frag);
    if (name == "grid.vert") return std::string(embedded::grid_vert);
    if (name == "grid.frag") return std::string(embedded::grid_frag);
    if (name == "overlay.vert") return std::string(embedded::overlay_vert);
    if (name == "overlay.frag") return std::string(embedded::overlay_frag);
    throw Error("GL: no embedded shader " + name);
}

namespace {

std::string oneLine(std::string log) {
    for (char& c : log)
        if (c == '\n' || c == '\r') c = ' ';
    while (!log.empty() && log.back() == ' ') log.pop_back();
    return log;
}

// The info log of a shader or program, on one line (glGetShaderiv + glGetShaderInfoLog, or the
// program pair).
template <class GetIv, class GetLog>
std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
    GLint len = 0;
    getIv(object, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    getLog(object, len, nullptr, log.data());
    return oneLine(log.c_str());
}

GLuint compile(GLenum type, const std::string& name, const std::string& source) {
    GLuint s = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::string log = infoLog(s, glGetShaderiv, glGetShaderInfoLog);
        glDeleteShader(s);
        throw Error("GL: shader " + name + ": " + log);
    }
    return s;
}

}  // namespace

unsigned compileProgram(const std::string& vertexName, const std::string& fragmentName,
                        const std::string& overrideDir) {
    GLuint vs = compile(GL_VERTEX_SHADER, vertexName, shaderSource(vertexName, overrideDir));
    GLuint fs;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragmentName, shaderSource(fragmentName, overrideDir));
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string log = infoLog(p, glGetProgramiv, glGetProgramInfoLog);
        glDeleteProgram(p);
        throw Error("GL: program " + vertexName + " + " + fragmentName + ": " + log);
    }
    return p;
}

}  // namespace paprsek
