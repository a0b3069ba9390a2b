// An OpenGL 3.3 core context in a GLFW window (see context.hpp). GLFW_INCLUDE_NONE keeps
// GLFW from including a GL header, so glad's declarations are the only ones; the functions
// are loaded with glfwGetProcAddress. GLFW opens libGL itself at run time; nothing here
// links it (PLATFORM.md).
#include "render/context.hpp"

#include <glad/gl.h>
// glad first, then GLFW without its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace rs::render {

namespace {

/// The last GLFW error, for the exception that follows a failed call.
thread_local std::string last_glfw_error;

void onGlfwError(int code, const char* description) {
  last_glfw_error = std::string(description ? description : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

}  // namespace

struct WindowContext::Impl {
  GLFWwindow* window = nullptr;
};

WindowContext::WindowContext(int width, int height, const std::string& title, int samples, bool visible)
    : impl_(std::make_unique<Impl>()) {
  glfwSetErrorCallback(onGlfwError);
  if (glfwInit() == GLFW_FALSE)
    throw ContextError("cannot start GLFW: " + (last_glfw_error.empty() ? std::string("no display?") : last_glfw_error));
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, samples > 1 ? samples : 0);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  impl_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!impl_->window) {
    glfwTerminate();
    throw ContextError("cannot open a window with an OpenGL 3.3 core context: " + last_glfw_error);
  }
  makeCurrent();
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)) == 0) {
    glfwDestroyWindow(impl_->window);
    glfwTerminate();
    throw ContextError("cannot load the OpenGL functions through glfwGetProcAddress");
  }
}

WindowContext::~WindowContext() {
  if (impl_ && impl_->window) {
    glfwDestroyWindow(impl_->window);
    glfwTerminate();
  }
}

void WindowContext::makeCurrent() { glfwMakeContextCurrent(impl_->window); }

void WindowContext::swapBuffers() { glfwSwapBuffers(impl_->window); }

void WindowContext::pollEvents() { glfwPollEvents(); }

bool WindowContext::shouldClose() const { return glfwWindowShouldClose(impl_->window) == GLFW_TRUE; }

void WindowContext::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(impl_->window, &width, &height);
}

void* WindowContext::nativeHandle() const { return impl_->window; }

std::string WindowContext::description() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(version ? version : "?") + ", " + (renderer ? renderer : "?");
}

}  // namespace rs::render
