#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <algorithm>
#include <cstring>

#include <fictel/sim/offscreen_renderer.h>

namespace fictel::sim {

struct OffscreenRenderer::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

std::string eglError(const char* what) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", what, eglGetError());
  return buf;
}

// Mesa's surfaceless platform needs no display server; plain EGL_DEFAULT_DISPLAY otherwise.
EGLDisplay headlessDisplay() {
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display != nullptr) {
    EGLDisplay d =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) return d;
  }
  return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

}  // namespace

std::unique_ptr<OffscreenRenderer> OffscreenRenderer::create(const mjModel& model, int width,
                                                             int height, std::string* error) {
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
  r->egl_ = std::make_unique<Egl>();
  Egl& e = *r->egl_;
  e.display = headlessDisplay();
  EGLint major = 0, minor = 0;
  if (e.display == EGL_NO_DISPLAY || eglInitialize(e.display, &major, &minor) != EGL_TRUE) {
    *error = eglError("eglInitialize");
    return nullptr;
  }
  const EGLint attributes[] = {EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(e.display, attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    *error = eglError("eglChooseConfig");
    return nullptr;
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    *error = eglError("eglBindAPI");
    return nullptr;
  }
  e.context = eglCreateContext(e.display, config, EGL_NO_CONTEXT, nullptr);
  if (e.context == EGL_NO_CONTEXT) {
    *error = eglError("eglCreateContext");
    return nullptr;
  }
  if (eglMakeCurrent(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, e.context) != EGL_TRUE) {
    *error = eglError("eglMakeCurrent (surfaceless)");
    return nullptr;
  }
  r->model_ = mj_copyModel(nullptr, &model);
  r->model_->vis.global.offwidth = width;
  r->model_->vis.global.offheight = height;
  mjv_defaultScene(&r->scene_);
  mjv_defaultOption(&r->option_);
  mjr_defaultContext(&r->context_);
  mjv_makeScene(r->model_, &r->scene_, 2000);
  mjr_makeContext(r->model_, &r->context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &r->context_);
  if (r->context_.currentBuffer != mjFB_OFFSCREEN || r->context_.offWidth < width ||
      r->context_.offHeight < height) {
    *error = "MuJoCo could not make a " + std::to_string(width) + " x " + std::to_string(height) +
             " offscreen buffer";
    return nullptr;
  }
  r->width_ = width;
  r->height_ = height;
  return r;
}

OffscreenRenderer::~OffscreenRenderer() {
  if (egl_ && egl_->context != EGL_NO_CONTEXT) {
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context);
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(egl_->display, egl_->context);
  }
  if (model_ != nullptr) mj_deleteModel(model_);
}

bool OffscreenRenderer::render(const mjData& data, const SnapshotCamera& camera,
                               std::vector<std::uint8_t>& rgb, std::string* error,
                               const Environment* decor) {
  if (eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context) != EGL_TRUE) {
    *error = eglError("eglMakeCurrent");
    return false;
  }
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat[i];
  cam.distance = camera.distance_m;
  cam.azimuth = camera.azimuth_deg;
  cam.elevation = camera.elevation_deg;
  // mjv_updateScene reads the data only; MuJoCo's signature takes it non-const.
  mjv_updateScene(model_, const_cast<mjData*>(&data), &option_, nullptr, &cam, mjCAT_ALL, &scene_);
  if (decor != nullptr) decor->decorate(scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width_) * height_ * 3);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &context_);
  rgb.resize(bottom_up.size());
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int r = 0; r < height_; ++r) {
    std::memcpy(rgb.data() + r * row, bottom_up.data() + (height_ - 1 - r) * row, row);
  }
  return true;
}

}  // namespace fictel::sim
