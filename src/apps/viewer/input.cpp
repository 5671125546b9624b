// The viewer's input: keys, the mouse and the --script tokens that stand for them.
#include "apps/viewer/viewer.h"

namespace paprsek::viewer {

const std::vector<const char*>& helpLines() {
    static const std::vector<const char*> lines = {
        "Esc        quit",
        "H          this help",
        "O          on-screen display on/off",
        "1 2 3      thesis scenes 1, 2, 3",
        "T          textures on/off",
        "M          grid squares (32, 16, 8, 4 px)",
        "G          show the grid",
        "U          subsampling on/off",
        "N          minimum square (1, 2, 4)",
        "F          fill of uniform squares (gl, cpu, exact)",
        "I          primary rays (trace, id-raw, id-exact)",
        "+ -        tessellation (auto, levels 0-5)",
        "V          view (shaded, id, normal, depth, cost)",
        "Space      animation on/off",
        "Drag       orbit (mouse)",
        "Wheel      closer / farther",
        "W A S D    fly; Q E down/up",
        "R          reset the camera",
        "C          print the camera as scene JSON",
        "P          screenshot (paprsek-N.png)",
        "B          refine at rest (jittered samples averaged) on/off",
        "[ ]        previous / next scene file in the scene's folder",
        "Drop       open a scene file dropped on the window",
    };
    return lines;
}

int keyFromToken(const std::string& t) {
    if (t == "resize") return kScriptResize;
    if (t == "wheel-up") return kScriptWheelUp;
    if (t == "wheel-down") return kScriptWheelDown;
    if (t == "drag-left") return kScriptDragLeft;
    if (t == "drag-right") return kScriptDragRight;
    if (t == "drag-up") return kScriptDragUp;
    if (t == "drag-down") return kScriptDragDown;
    if (t == "esc") return GLFW_KEY_ESCAPE;
    if (t == "space") return GLFW_KEY_SPACE;
    if (t == "plus" || t == "+") return GLFW_KEY_EQUAL;
    if (t == "minus" || t == "-") return GLFW_KEY_MINUS;
    if (t == "[") return GLFW_KEY_LEFT_BRACKET;
    if (t == "]") return GLFW_KEY_RIGHT_BRACKET;
    if (t.size() == 1 && std::isalpha(static_cast<unsigned char>(t[0])))
        return GLFW_KEY_A + (std::tolower(static_cast<unsigned char>(t[0])) - 'a');
    if (t.size() == 1 && std::isdigit(static_cast<unsigned char>(t[0])))
        return GLFW_KEY_0 + (t[0] - '0');
    throw Error("view: unknown key \"" + t +
                "\" in --script (letters, digits, esc, space, +, -, [, ], resize, wheel-up, "
                "wheel-down, drag-left, drag-right, drag-up, drag-down)");
}

namespace {

// v turned by angle about the unit axis k (Rodrigues).
Vec3 turn(const Vec3& v, const Vec3& k, float angle) {
    const float c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0f - c);
}

// The + and - keys: impostor spheres below icosphere level 0, levels up to 5.
void stepTessellation(TessOptions& tess, int step, float errorPx) {
    const bool level = !tess.impostors && tess.errorPx == 0.0f &&
                       tess.sphere.kind == SphereTessellation::Kind::Icosphere;
    const int next = std::clamp((level ? tess.sphere.level : -1) + step, -1, 5);
    tess.impostors = next < 0;
    tess.errorPx = next < 0 ? errorPx : 0.0f;
    tess.sphere = SphereTessellation{};
    if (next >= 0) tess.sphere.level = next;
}

}  // namespace

void Viewer::key(int k) {
    switch (k) {
        case kScriptResize: {
            // In halves of the opening size: wider, taller, then back to where it began.
            static const int kHalves[3][2] = {{3, 2}, {2, 3}, {2, 2}};
            const int* f = kHalves[resizes_++ % 3];
            glfwSetWindowSize(window_->handle(), baseWidth_ * f[0] / 2, baseHeight_ * f[1] / 2);
            break;
        }
        case kScriptWheelUp:
        case kScriptWheelDown:
            scroll_ += k == kScriptWheelUp ? 1.0 : -1.0;
            break;
        case kScriptDragLeft:
        case kScriptDragRight:
        case kScriptDragUp:
        case kScriptDragDown:
            scriptDragX_ += k == kScriptDragLeft ? -100.0 : k == kScriptDragRight ? 100.0 : 0.0;
            scriptDragY_ += k == kScriptDragUp ? -100.0 : k == kScriptDragDown ? 100.0 : 0.0;
            break;
        case GLFW_KEY_ESCAPE:
            quit_ = true;
            break;
        case GLFW_KEY_H:
            help_ = !help_;
            break;
        case GLFW_KEY_O:
            osd_ = !osd_;
            break;
        case GLFW_KEY_1:
        case GLFW_KEY_2:
        case GLFW_KEY_3:
            tryOpen(builtInScene(k - GLFW_KEY_0));
            break;
        case GLFW_KEY_LEFT_BRACKET:
        case GLFW_KEY_RIGHT_BRACKET: {
            const std::string next = sceneInFolder(k == GLFW_KEY_RIGHT_BRACKET ? 1 : -1);
            if (!next.empty()) tryOpen(next);
            break;
        }
        default:
            frameKey(k);
            break;
    }
}

// The keys that change the frame's setup.
void Viewer::frameKey(int k) {
    switch (k) {
        case GLFW_KEY_T:
            setup_.frame.trace.textures = !setup_.frame.trace.textures;
            break;
        case GLFW_KEY_M:
            gridSquare_ = nextIn(kGridSquares, gridSquare_);
            keepMode();
            break;
        case GLFW_KEY_G:
            showGrid_ = !showGrid_;
            break;
        case GLFW_KEY_U:
            subsample_ = !subsample_;
            keepMode();
            break;
        case GLFW_KEY_N:
            setup_.frame.grid.minSquare = nextIn(kMinSquares, setup_.frame.grid.minSquare);
            break;
        case GLFW_KEY_F:
            setup_.frame.grid.fill = nextIn(kFills, setup_.frame.grid.fill);
            break;
        case GLFW_KEY_I:
            setup_.frame.primary = setup_.frame.primary == PrimaryMode::IdFallback
                                       ? PrimaryMode::IdExact
                                       : nextIn(kPrimaryModes, setup_.frame.primary);
            keepMode();
            break;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD:
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT:
            stepTessellation(setup_.tess, k == GLFW_KEY_EQUAL || k == GLFW_KEY_KP_ADD ? 1 : -1,
                             args_.frame.tessError);
            break;
        case GLFW_KEY_V:
            view_ = (view_ + 1) % 5;
            break;
        default:
            sceneKey(k);
            break;
    }
}

// The keys of the scene and the camera: animation, reset, print, screenshot.
void Viewer::sceneKey(int k) {
    switch (k) {
        case GLFW_KEY_SPACE:
            animate_ = !animate_;
            if (!animate_) {  // back to the resting scene
                *scene_ = *base_;
                if (pipeline_) pipeline_->sceneChanged();
            }
            break;
        case GLFW_KEY_R:
            resetCamera();
            break;
        case GLFW_KEY_B:
            refineMax_ = refineMax_ > 0 ? 0 : args_.refine > 0 ? args_.refine : 64;
            break;
        case GLFW_KEY_C: {
            // In the file's coordinates (SceneDesc::origin), to paste into the scene file.
            const CameraDesc& c = camera_;
            const glm::dvec3 at = glm::dvec3(c.position) + base_->origin,
                             look = glm::dvec3(c.lookAt) + base_->origin;
            // (Far from the origin with every digit that matters; near it as floats print.)
            const char* format =
                base_->origin == glm::dvec3(0.0)
                    ? "\"camera\": {\"position\": [%g, %g, %g], \"look_at\": [%g, %g, %g], "
                      "\"up\": [%g, %g, %g], \"fov\": %g}\n"
                    : "\"camera\": {\"position\": [%.9g, %.9g, %.9g], \"look_at\": [%.9g, %.9g, "
                      "%.9g], \"up\": [%g, %g, %g], \"fov\": %g}\n";
            std::printf(format, at.x, at.y, at.z, look.x, look.y, look.z, c.up.x, c.up.y, c.up.z,
                        c.fovY);
            std::fflush(stdout);
            break;
        }
        case GLFW_KEY_P: {
            std::string name = "paprsek-" + std::to_string(++shots_) + ".png";
            screenshot(name);
            std::printf("view: screenshot %s\n", name.c_str());
            std::fflush(stdout);
            break;
        }
        default:
            break;
    }
}

// Orbit with the mouse, fly with WASD/QE, dolly with the wheel.
void Viewer::move(double dt) {
    GLFWwindow* w = window_->handle();
    Vec3 offset = camera_.position - camera_.lookAt;
    const float dist = glm::length(offset);
    const Vec3 up = glm::normalize(camera_.up);
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(w, &x, &y);
    const bool down = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    double dx = down && dragging_ ? x - lastX_ : 0.0, dy = down && dragging_ ? y - lastY_ : 0.0;
    dx += scriptDragX_;
    dy += scriptDragY_;
    scriptDragX_ = scriptDragY_ = 0.0;
    if (dx != 0.0 || dy != 0.0) {
        const float yaw = float(dx) * -0.005f, pitch = float(dy) * -0.005f;
        offset = turn(offset, up, yaw);
        const Vec3 right = glm::normalize(glm::cross(offset, up));
        Vec3 tilted = turn(offset, right, pitch);
        if (std::abs(glm::dot(glm::normalize(tilted), up)) < 0.98f) offset = tilted;
    }
    dragging_ = down;
    lastX_ = x;
    lastY_ = y;
    if (scroll_ != 0.0) offset *= float(std::pow(0.9, scroll_));
    scroll_ = 0.0;
    camera_.position = camera_.lookAt + offset;

    auto held = [&](int k) { return glfwGetKey(w, k) == GLFW_PRESS || heldThisFrame_ == k; };
    const Vec3 forward = -glm::normalize(offset), right = glm::normalize(glm::cross(forward, up));
    Vec3 step(0.0f);
    if (held(GLFW_KEY_W)) step += forward;
    if (held(GLFW_KEY_S)) step -= forward;
    if (held(GLFW_KEY_D)) step -= right;  // right-handed: cross(forward, up) points left
    if (held(GLFW_KEY_A)) step += right;
    if (held(GLFW_KEY_E)) step += up;
    if (held(GLFW_KEY_Q)) step -= up;
    const Vec3 delta = step * (0.6f * dist * float(dt));
    camera_.position += delta;
    camera_.lookAt += delta;
}

}  // namespace paprsek::viewer
