#include "tuft/vtk/toon.h"

#include <vtkOpenGLPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace tuft::vtk {

namespace {

std::string glslFloat(double value) {
  // Fixed notation with a decimal point: GLSL has no implicit int -> float in constructors
  // of older profiles, and exponents would be legal but unreadable.
  std::string text = std::to_string(value);
  if (text.find('.') == std::string::npos) text += ".0";
  return text;
}

std::string glslVec3(const std::array<double, 3>& v) {
  return "vec3(" + glslFloat(v[0]) + ", " + glslFloat(v[1]) + ", " + glslFloat(v[2]) + ")";
}

// Replaces VTK's lighting (whatever lights the renderer has) by bands of the surface colour.
// VTK's Color::Impl has set diffuseColor (the property's or the interpolated vertex colour)
// and opacity, and Normal::Impl the unit view-space normal facing the viewer.
std::string toonLightCode(const ToonOptions& o) {
  const double length = std::sqrt(o.lightDirection[0] * o.lightDirection[0] +
                                  o.lightDirection[1] * o.lightDirection[1] +
                                  o.lightDirection[2] * o.lightDirection[2]);
  std::array<double, 3> light = o.lightDirection;
  if (length > 0) {
    for (double& c : light) c /= length;
  } else {
    light = {0, 0, 1};
  }
  return "  float toonNL = dot(normalVCVSOutput, " + glslVec3(light) + ");\n" +
         "  float toonBand = " + glslFloat(o.shadowBrightness) + ";\n" + "  if (toonNL > " +
         glslFloat(o.shadowThreshold) + ") toonBand = " + glslFloat(o.halfShadowBrightness) +
         ";\n" + "  if (toonNL > " + glslFloat(o.litThreshold) +
         ") toonBand = " + glslFloat(o.litBrightness) + ";\n" + "  if (toonNL > " +
         glslFloat(o.highlightThreshold) + ") toonBand = " + glslFloat(o.highlightBrightness) +
         ";\n" + "  gl_FragData[0] = vec4(clamp(diffuseColor * toonBand, 0.0, 1.0), opacity);\n";
}

// Pushes each vertex out along its normal by a fixed number of pixels: the direction is the
// normal's image on the screen, so the outline keeps its width at any distance and zoom.
const char* const kOutlinePositionCode = R"(
  vec4 toonClip = MCDCMatrix * vertexMC;
  // d(xy/w) along the normal, times w^2 (> 0, so the direction is kept), in pixels.
  vec4 toonAlong = MCDCMatrix * vec4(normalMC, 0.0);
  vec2 toonDir = (toonAlong.xy * toonClip.w - toonClip.xy * toonAlong.w) * toonViewport;
  float toonLength = length(toonDir);
  if (toonLength > 1e-12) toonClip.xy += toonDir / toonLength * toonOutlineScale * toonClip.w;
  vertexVCVSOutput = MCVCMatrix * vertexMC;
  gl_Position = toonClip;
)";

} // namespace

void applyToonShading(vtkActor* actor, const ToonOptions& options) {
  if (!actor) return;
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  shaders->ClearAllFragmentShaderReplacements();
  shaders->AddFragmentShaderReplacement("//VTK::Light::Impl", true, toonLightCode(options), false);
}

void removeToonShading(vtkActor* actor) {
  if (!actor) return;
  actor->GetShaderProperty()->ClearAllFragmentShaderReplacements();
}

vtkSmartPointer<vtkActor> makeOutlineActor(vtkPolyData* surface, int width, int height,
                                           const ToonOptions& options) {
  auto mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  auto outline = vtkSmartPointer<vtkActor>::New();
  outline->SetMapper(mapper);
  outline->PickableOff();
  vtkProperty* property = outline->GetProperty();
  // Only the far side of the pushed-out shell is drawn; the surface itself hides the rest.
  property->FrontfaceCullingOn();
  property->BackfaceCullingOff();
  // Lighting stays on so that VTK passes the normals to the vertex shader; the colour is
  // all ambient.
  property->SetAmbient(1.0);
  property->SetDiffuse(0.0);
  property->SetSpecular(0.0);
  const auto& c = options.outlineColor;
  property->SetColor(c[0], c[1], c[2]);
  vtkShaderProperty* shaders = outline->GetShaderProperty();
  // The uniforms toonViewport and toonOutlineScale are declared by VTK from the custom
  // uniforms set in setOutlineViewport.
  shaders->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true, kOutlinePositionCode, false);
  // A flat outline colour whatever the lights.
  shaders->AddFragmentShaderReplacement(
      "//VTK::Light::Impl", true,
      "  gl_FragData[0] = vec4(" + glslVec3(options.outlineColor) + ", 1.0);\n", false);
  setOutlineViewport(outline, width, height, options);
  return outline;
}

void setOutlineViewport(vtkActor* outline, int width, int height, const ToonOptions& options) {
  if (!outline) return;
  const float w = static_cast<float>(std::max(width, 1));
  const float h = static_cast<float>(std::max(height, 1));
  // NDC spans 2 units over the viewport: half the size in pixels per NDC unit.
  const float viewport[2] = {w / 2.0f, h / 2.0f};
  const auto px = static_cast<float>(options.outlineWidth);
  const float scale[2] = {2.0f * px / w, 2.0f * px / h};
  vtkUniforms* uniforms = outline->GetShaderProperty()->GetVertexCustomUniforms();
  uniforms->SetUniform2f("toonViewport", viewport);
  uniforms->SetUniform2f("toonOutlineScale", scale);
}

} // namespace tuft::vtk
