#include "apps/demo/glfw_window.hpp"
#include "engine/core/error.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace snell::demo {
namespace {

std::string last_glfw_error() {
  const char* text = nullptr;
  int code = glfwGetError(&text);
  if (code == GLFW_NO_ERROR) return "no GLFW error reported";
  return fmt::format("GLFW error 0x{:x}: {}", code, text ? text : "?");
}

} // namespace

GlfwLibrary::GlfwLibrary() {
  if (!glfwInit())
    fail(ErrorKind::Unsupported, "cannot open a window: glfwInit failed ({}); is DISPLAY or WAYLAND_DISPLAY set?",
         last_glfw_error());
  if (!glfwVulkanSupported()) {
    auto why = last_glfw_error();
    glfwTerminate();
    fail(ErrorKind::Unsupported, "GLFW found no Vulkan loader with window-surface support ({})", why);
  }
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

std::vector<std::string> GlfwLibrary::required_instance_extensions() const {
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  if (!names)
    fail(ErrorKind::Unsupported, "GLFW cannot present Vulkan on this display ({})", last_glfw_error());
  return std::vector<std::string>(names, names + n);
}

void Window::Destroy::operator()(GLFWwindow* w) const { glfwDestroyWindow(w); }

Window::Window(const GlfwLibrary&, int width, int height, const std::string& title) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_.reset(glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr));
  if (!window_) fail(ErrorKind::Unsupported, "cannot create a {}x{} window ({})", width, height, last_glfw_error());
  glfwSetWindowUserPointer(window_.get(), this);
  glfwSetKeyCallback(window_.get(), &Window::on_key);
  glfwSetFramebufferSizeCallback(window_.get(), &Window::on_resize);
  glfwSetMouseButtonCallback(window_.get(), &Window::on_mouse_button);
  glfwSetCursorPosCallback(window_.get(), &Window::on_cursor);
  glfwGetCursorPos(window_.get(), &cursor_x_, &cursor_y_);
}

Window::~Window() = default;

bool Window::should_close() const { return glfwWindowShouldClose(window_.get()); }
void Window::request_close() { glfwSetWindowShouldClose(window_.get(), GLFW_TRUE); }
void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_.get(), title.c_str()); }
void Window::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_.get(), &width, &height); }
bool Window::key_down(int key) const { return glfwGetKey(window_.get(), key) == GLFW_PRESS; }

InputEvents Window::take_events() {
  glfwPollEvents();
  return std::exchange(events_, InputEvents{});
}

void Window::wait_events() { glfwWaitEvents(); }

void Window::on_key(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  static_cast<Window*>(glfwGetWindowUserPointer(w))->events_.pressed.push_back(key);
}

void Window::on_resize(GLFWwindow* w, int, int) {
  static_cast<Window*>(glfwGetWindowUserPointer(w))->events_.resized = true;
}

void Window::on_mouse_button(GLFWwindow* w, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  // cursor_x_/y_ already hold the position at the press (from on_cursor, in
  // event order); glfwGetCursorPos here would give the position at poll time.
  if (action == GLFW_PRESS) {
    ++self->buttons_held_;
  } else if (action == GLFW_RELEASE && self->buttons_held_ > 0) {
    --self->buttons_held_;
  }
}

void Window::on_cursor(GLFWwindow* w, double x, double y) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  if (self->buttons_held_ > 0) {
    self->events_.drag_dx += x - self->cursor_x_;
    self->events_.drag_dy += y - self->cursor_y_;
  }
  self->cursor_x_ = x;
  self->cursor_y_ = y;
}

} // namespace snell::demo
