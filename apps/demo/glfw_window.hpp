#pragma once
// GLFW for the demo: the library (glfwInit/glfwTerminate) and one resizable
// window without a client API (Vulkan draws into it), with the input the
// demo reads: key presses since the last poll, mouse drag, resize flag.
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
  bool mouse_down() const;  // left or right button
  void cursor(double& x, double& y) const;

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

  std::unique_ptr<GLFWwindow, Destroy> window_;
  InputEvents events_;
};

} // namespace snell::demo
