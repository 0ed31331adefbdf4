#include "overlay.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <utility>

#include "atmosphere/quality_presets.h"

namespace atmosphere_demo {

using atmosphere::Error;
using atmosphere::Result;

namespace {

// A combo box over `names`; true when the choice changed.
bool combo(const char* label, const std::vector<std::string>& names, std::string& current) {
  bool changed = false;
  if (ImGui::BeginCombo(label, current.c_str())) {
    for (const std::string& name : names) {
      const bool selected = name == current;
      if (ImGui::Selectable(name.c_str(), selected)) {
        changed = !selected;
        current = name;
      }
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

void slider(const char* label, double& value, double lo, double hi, const char* format,
            bool logarithmic = false) {
  ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &lo, &hi, format,
                      logarithmic ? ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_NoRoundToFormat
                                  : ImGuiSliderFlags_None);
}

// A titled section (ImGui 1.86 has no SeparatorText).
void section(const char* title) {
  ImGui::Separator();
  ImGui::TextUnformatted(title);
}

void help_bar(const std::string& help) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x, viewport->WorkPos.y + viewport->WorkSize.y),
                          ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(viewport->WorkSize.x, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.5f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  if (ImGui::Begin("help", nullptr, flags)) ImGui::TextWrapped("%s", help.c_str());
  ImGui::End();
}

}  // namespace

Result<Overlay> Overlay::create(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the user's directory
  ImGui::StyleColorsDark();
  if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) {
    ImGui::DestroyContext();
    return Error{"Dear ImGui's GLFW backend does not start"};
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return Error{"Dear ImGui's OpenGL 3 backend does not start (it loads libGL.so.1 itself)"};
  }
  Overlay overlay;
  overlay.live_ = true;
  return overlay;
}

Overlay::Overlay(Overlay&& other) noexcept : live_(std::exchange(other.live_, false)) {}

Overlay::~Overlay() {
  if (!live_) return;
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool Overlay::wants_keyboard() const { return live_ && ImGui::GetIO().WantCaptureKeyboard; }
bool Overlay::wants_mouse() const { return live_ && ImGui::GetIO().WantCaptureMouse; }

DemoAction Overlay::draw(DemoSettings& s, const std::vector<AtmosphereEntry>& atmospheres,
                         const OverlayStatus& status) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  DemoAction action = DemoAction::kNone;

  ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(470.0f, 0.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.75f);
  if (ImGui::Begin("atmosphere")) {
    ImGui::PushItemWidth(-170.0f);  // room for the labels
    ImGui::Text("frame time %.1f ms (mean over 0.5 s), last %.1f ms", status.smoothed_frame_ms,
                status.frame_ms);
    ImGui::TextDisabled("%s", status.gl.c_str());

    section("Sun");
    slider("elevation (deg)", s.sun_elevation_deg, -90.0, 90.0, "%.1f");
    slider("azimuth (deg)", s.sun_azimuth_deg, 0.0, 360.0, "%.1f");
    section("Camera");
    slider("altitude (m)", s.altitude_m, kMinAltitudeM, kMaxAltitudeM, "%.3g", true);
    slider("yaw (deg)", s.yaw_deg, 0.0, 360.0, "%.1f");
    slider("pitch (deg)", s.pitch_deg, -kMaxPitchDeg, kMaxPitchDeg, "%.1f");
    slider("field of view (deg)", s.fov_deg, kMinFovDeg, kMaxFovDeg, "%.1f");
    slider("exposure (cd^-1 m^2)", s.exposure, kMinExposure, kMaxExposure, "%.3g", true);
    section("Fog");
    combo("fog", fog_choice_names(), s.fog);
    slider("density (x)", s.fog_density_scale, kMinFogDensityScale, kMaxFogDensityScale, "%.3g",
           true);
    section("Atmosphere and quality");
    std::vector<std::string> names;
    for (const AtmosphereEntry& e : atmospheres) names.push_back(e.name);
    std::string current = names.empty() ? "" : names[static_cast<size_t>(s.atmosphere)];
    if (combo("atmosphere", names, current)) {
      for (size_t i = 0; i < names.size(); ++i) {
        if (names[i] == current) s.atmosphere = static_cast<int>(i);
      }
    }
    combo("quality", atmosphere::quality_preset_names(), s.quality);
    ImGui::Checkbox("multiple scattering", &s.multiple_scattering);

    if (ImGui::Button("screenshot")) action = DemoAction::kScreenshot;
    ImGui::SameLine();
    if (ImGui::Button("with panel")) action = DemoAction::kScreenshotWithUi;
    ImGui::SameLine();
    if (ImGui::Button("reset")) action = DemoAction::kReset;
    if (!status.message.empty()) ImGui::TextWrapped("%s", status.message.c_str());

    section("Renderer, this frame");
    ImGui::TextWrapped("rebuilt: %s", status.rebuilt.c_str());
    ImGui::TextWrapped("last rebuild: %s", status.last_rebuild.c_str());
    if (status.report != nullptr &&
        ImGui::CollapsingHeader("report (RenderReport::summary)", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::TextWrapped("sky: %s", status.report->sky.summary().c_str());
      ImGui::TextWrapped("composite: %s", status.report->composite.summary().c_str());
    }
    ImGui::PopItemWidth();
  }
  ImGui::End();
  help_bar(help_line());

  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  clamp_settings(s, static_cast<int>(atmospheres.size()));
  return action;
}

}  // namespace atmosphere_demo
