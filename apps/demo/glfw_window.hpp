#pragma once
// GLFW for the demo: the library (glfwInit/glfwTerminate) and one resizable
// window without a client API (Vulkan draws into it), with the input the
// demo reads: key presses and mouse drags since the last poll (from the
// callbacks, so short presses and drags are not lost), keys held, resize flag.
#include <memory>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace snell::demo {

class GlfwLibrary {
public:
  GlfwLibrary();   // throws snell::Error Unsupported without a display or Vulkan loader
  ~GlfwLibrary();
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;

  // What vkCreateInstance needs for a window surface on this platform.
  std::vector<std::string> required_instance_extensions() const;
};

struct InputEvents {
  std::vector<int> pressed;  // GLFW key codes pressed since the last take_events()
  bool resized = false;      // framebuffer size changed since the last take_events()
  double drag_dx = 0, drag_dy = 0;  // cursor motion with a mouse button held, pixels (+x right, +y down)
};

class Window {
public:
  Window(const GlfwLibrary&, int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_.get(); }
  bool should_close() const;
  void request_close();
  void set_title(const std::string& title);
  void framebuffer_size(int& width, int& height) const;
  bool key_down(int key) const;

  // Polls GLFW and returns what happened since the last call.
  InputEvents take_events();
  // Blocks until an event arrives (used while minimised).
  void wait_events();

private:
  struct Destroy {
    void operator()(GLFWwindow* w) const;
  };
  static void on_key(GLFWwindow*, int key, int scancode, int action, int mods);
  static void on_resize(GLFWwindow*, int width, int height);
  static void on_mouse_button(GLFWwindow*, int button, int action, int mods);
  static void on_cursor(GLFWwindow*, double x, double y);

  std::unique_ptr<GLFWwindow, Destroy> window_;
  InputEvents events_;
  int buttons_held_ = 0;  // left/right buttons currently down
  double cursor_x_ = 0, cursor_y_ = 0;
};

} // namespace snell::demo
