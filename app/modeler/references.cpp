//! \file references.cpp
//! Reference images in the modeler (references.h): the planes behind the head, their
//! visibility by camera direction, the dialog, and the main window's menu entry.

#include "references.h"

#include "document.h"
#include "hairview.h"
#include "mainwindow.h"

#include "tuft/error.h"
#include "tuft/vtk/look.h"
#include "tuft/vtk/render.h"

#include <QAction>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTimer>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkJPEGReader.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>

namespace fs = std::filesystem;

namespace tuft::modeler {

namespace {

// The largest picture read, in pixels a side (readPng's limit too).
constexpr int kMaxReferencePixels = 8192;

Vec3 toVec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

} // namespace

ReferencePicture readReferencePicture(const std::string& path) {
  ReferencePicture picture;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code error;
    picture.problem =
        fs::exists(path, error) ? QObject::tr("cannot be read") : QObject::tr("no such file");
    return picture;
  }
  unsigned char start[8] = {};
  in.read(reinterpret_cast<char*>(start), sizeof start);
  const auto got = in.gcount();
  in.close();
  const bool png =
      got == 8 && start[0] == 0x89 && start[1] == 'P' && start[2] == 'N' && start[3] == 'G';
  const bool jpeg = got >= 3 && start[0] == 0xFF && start[1] == 0xD8 && start[2] == 0xFF;
  try {
    if (png) {
      picture.image = tuft::vtk::readPng(path); // libpng under its error handling
    } else if (jpeg) {
      auto reader = vtkSmartPointer<vtkJPEGReader>::New();
      reader->SetFileName(path.c_str());
      if (!reader->CanReadFile(path.c_str())) {
        picture.problem = QObject::tr("not a JPEG file VTK can read");
        return picture;
      }
      reader->UpdateInformation();
      int extent[6] = {0, -1, 0, -1, 0, -1};
      reader->GetDataExtent(extent);
      const int width = extent[1] - extent[0] + 1;
      const int height = extent[3] - extent[2] + 1;
      if (width < 1 || height < 1 || width > kMaxReferencePixels || height > kMaxReferencePixels) {
        picture.problem = QObject::tr("a JPEG of %1 x %2 pixels (1..%3 a side are read)")
                              .arg(width)
                              .arg(height)
                              .arg(kMaxReferencePixels);
        return picture;
      }
      reader->Update();
      vtkImageData* output = reader->GetOutput();
      int dims[3] = {0, 0, 0};
      if (output) output->GetDimensions(dims);
      if (!output || dims[0] != width || dims[1] != height || !output->GetPointData() ||
          !output->GetPointData()->GetScalars()) {
        picture.problem = QObject::tr("a corrupt or truncated JPEG file");
        return picture;
      }
      picture.image = vtkSmartPointer<vtkImageData>::New();
      picture.image->DeepCopy(output);
    } else {
      picture.problem = QObject::tr("not a PNG or JPEG file");
    }
  } catch (const std::exception& e) {
    picture.image = nullptr;
    picture.problem = QString::fromStdString(e.what());
  }
  return picture;
}

// ---------------------------------------------------------------------------------------------

ReferenceImages::ReferenceImages(Document* document, HairView* view, QObject* parent)
    : QObject(parent), document_(document), view_(view) {
  observer_ = vtkSmartPointer<vtkCallbackCommand>::New();
  observer_->SetClientData(this);
  observer_->SetCallback(&ReferenceImages::onStart);
  renderer_ = view_->renderer(); // held: the view may go first when the window closes
  observerTag_ = renderer_->AddObserver(vtkCommand::StartEvent, observer_);
  connect(document_, &Document::projectChanged, this, &ReferenceImages::update);
  connect(document_, &Document::headChanged, this, &ReferenceImages::update);
  update();
}

ReferenceImages::~ReferenceImages() {
  renderer_->RemoveObserver(observerTag_);
  for (auto& [name, plane] : planes_)
    if (plane.actor) renderer_->RemoveActor(plane.actor);
}

vtkActor* ReferenceImages::actor(const std::string& view) const {
  const auto it = planes_.find(view);
  return it == planes_.end() ? nullptr : it->second.actor.Get();
}

bool ReferenceImages::shown(const std::string& view) const {
  vtkActor* plane = actor(view);
  return plane && plane->GetVisibility() != 0;
}

QString ReferenceImages::problem(const std::string& view) const {
  const auto it = planes_.find(view);
  return it == planes_.end() ? QString() : it->second.problem;
}

void ReferenceImages::update() {
  const Project& project = document_->project();
  const HeadData& head = document_->head();
  double bounds[6] = {-1, 1, -1, 1, -1, 1};
  if (head.polyData && head.polyData->GetNumberOfPoints() > 0) head.polyData->GetBounds(bounds);
  const Vec3 h = head.mesh.center;

  std::map<std::string, Plane> planes;
  for (const ReferenceImage& reference : project.references) {
    const tuft::vtk::StandardView* standard = tuft::vtk::findStandardView(reference.view);
    if (!standard) continue;
    Plane plane;
    plane.reference = reference;

    // The picture, read again only when the file changed.
    const QFileInfo info(QString::fromStdString(reference.image));
    const qint64 modified = info.exists() ? info.lastModified().toMSecsSinceEpoch() : -1;
    const qint64 size = info.exists() ? info.size() : -1;
    auto cached = cache_.find(reference.image);
    bool fresh = false;
    if (cached == cache_.end() || cached->second.modified != modified ||
        cached->second.size != size) {
      cached = cache_
                   .insert_or_assign(reference.image,
                                     Cached{modified, size, readReferencePicture(reference.image)})
                   .first;
      fresh = true;
    }
    const ReferencePicture& picture = cached->second.picture;
    if (!picture.image) {
      plane.problem = picture.problem;
      const QString message = tr("Reference image %1 (%2 view): %3; it is not shown")
                                  .arg(QString::fromStdString(reference.image),
                                       QString::fromStdString(reference.view), picture.problem);
      const auto old = planes_.find(reference.view);
      const bool known = !fresh && old != planes_.end() && old->second.reference == reference;
      if (!known) {
        lastWarning_ = message;
        std::fprintf(stderr, "tuft-modeler: warning: %s\n", qPrintable(message));
        // After the action that caused it has said what it did (Opened ...).
        QTimer::singleShot(0, this, [this, message] { emit warning(message); });
      }
      planes.emplace(reference.view, std::move(plane));
      continue;
    }

    // The plane: facing the view, just behind the head's bounds, centred on H (plus the
    // offset), its height in world units and its width after the picture's aspect.
    const Vec3 towards = toVec(standard->towardsCamera);
    const Vec3 up = toVec(standard->up);
    const Vec3 right = glm::cross(-towards, up);
    double depth = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p(bounds[(corner & 1) ? 1 : 0], bounds[(corner & 2) ? 3 : 2],
                   bounds[(corner & 4) ? 5 : 4]);
      depth = std::max(depth, glm::dot(p - h, -towards));
    }
    const double extent = std::abs(up.x) * (bounds[1] - bounds[0]) +
                          std::abs(up.y) * (bounds[3] - bounds[2]) +
                          std::abs(up.z) * (bounds[5] - bounds[4]);
    depth += 0.01 * extent;
    const double height = reference.height ? *reference.height : extent;
    int dims[3] = {1, 1, 1};
    picture.image->GetDimensions(dims);
    const double width = height * dims[0] / std::max(1, dims[1]);
    const Vec3 centre =
        h + right * reference.offset[0] + up * reference.offset[1] - towards * depth;
    const Vec3 origin = centre - right * (width / 2) - up * (height / 2);
    const Vec3 point1 = origin + right * width;
    const Vec3 point2 = origin + up * height;

    auto source = vtkSmartPointer<vtkPlaneSource>::New();
    source->SetOrigin(origin.x, origin.y, origin.z);
    source->SetPoint1(point1.x, point1.y, point1.z);
    source->SetPoint2(point2.x, point2.y, point2.z);
    source->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    source->Update();
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(source->GetOutputPort());
    auto texture = vtkSmartPointer<vtkTexture>::New();
    texture->SetInputData(picture.image);
    texture->InterpolateOn();
    plane.actor = vtkSmartPointer<vtkActor>::New();
    plane.actor->SetMapper(mapper);
    plane.actor->SetTexture(texture);
    plane.actor->PickableOff();
    vtkProperty* property = plane.actor->GetProperty();
    property->LightingOff(); // the picture's own colours
    property->SetColor(1, 1, 1);
    property->SetOpacity(reference.opacity);
    plane.actor->SetVisibility(false);
    planes.emplace(reference.view, std::move(plane));
  }

  for (auto& [name, plane] : planes_)
    if (plane.actor) view_->renderer()->RemoveActor(plane.actor);
  planes_ = std::move(planes);
  for (auto& [name, plane] : planes_)
    if (plane.actor) view_->renderer()->AddActor(plane.actor);
  // Files no longer named are forgotten.
  for (auto it = cache_.begin(); it != cache_.end();) {
    const bool named = std::any_of(project.references.begin(), project.references.end(),
                                   [&](const ReferenceImage& r) { return r.image == it->first; });
    it = named ? std::next(it) : cache_.erase(it);
  }
  updateVisibility();
  view_->scheduleRender();
}

void ReferenceImages::updateVisibility() {
  vtkCamera* camera = view_->renderer()->GetActiveCamera();
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  const Vec3 direction(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]);
  const double length = glm::length(direction);
  const double limit = std::cos(kReferenceViewDegrees * 3.14159265358979323846 / 180.0);
  bool changed = false;
  for (auto& [name, plane] : planes_) {
    if (!plane.actor) continue;
    const tuft::vtk::StandardView* standard = tuft::vtk::findStandardView(name);
    const bool show = length > 0 && standard &&
                      glm::dot(direction / length, toVec(standard->towardsCamera)) >= limit;
    if (show != (plane.actor->GetVisibility() != 0)) {
      plane.actor->SetVisibility(show);
      changed = true;
    }
  }
  if (changed) view_->renderer()->ResetCameraClippingRange();
}

void ReferenceImages::onStart(vtkObject*, unsigned long, void* self, void*) {
  static_cast<ReferenceImages*>(self)->updateVisibility();
}

// ---------------------------------------------------------------------------------------------

ReferencePanel::ReferencePanel(Document* document, ReferenceImages* images, QWidget* parent)
    : QDialog(parent), document_(document), images_(images), view_(new QComboBox),
      image_(new QLineEdit), browse_(new QPushButton(tr("Browse..."))),
      remove_(new QPushButton(tr("Remove"))), opacity_(new QDoubleSpinBox),
      height_(new QDoubleSpinBox), right_(new QDoubleSpinBox), up_(new QDoubleSpinBox),
      note_(new QLabel) {
  setObjectName("referencePanel");
  setWindowTitle(tr("Reference Images"));
  for (const std::string& name : referenceViews())
    view_->addItem(QString::fromStdString(name), QString::fromStdString(name));
  view_->setObjectName("referenceView");
  image_->setObjectName("referenceImage");
  image_->setPlaceholderText(tr("PNG or JPEG file"));
  browse_->setObjectName("referenceBrowse");
  remove_->setObjectName("referenceRemove");
  // Enter in the image box commits the path; it must not press a button of the dialog.
  browse_->setAutoDefault(false);
  remove_->setAutoDefault(false);
  opacity_->setObjectName("referenceOpacity");
  opacity_->setRange(0.0, 1.0);
  opacity_->setSingleStep(0.05);
  opacity_->setDecimals(2);
  height_->setObjectName("referenceHeight");
  height_->setRange(0.0, 1e6);
  height_->setDecimals(3);
  height_->setSpecialValueText(tr("the head's height"));
  for (QDoubleSpinBox* box : {right_, up_}) {
    box->setRange(-1e6, 1e6);
    box->setDecimals(3);
  }
  right_->setObjectName("referenceRight");
  up_->setObjectName("referenceUp");
  note_->setObjectName("referenceNote");
  note_->setWordWrap(true);

  auto* file = new QHBoxLayout;
  file->addWidget(image_, 1);
  file->addWidget(browse_);
  file->addWidget(remove_);
  auto* form = new QFormLayout(this);
  form->addRow(tr("View"), view_);
  form->addRow(tr("Image"), file);
  form->addRow(tr("Opacity"), opacity_);
  form->addRow(tr("Height"), height_);
  form->addRow(tr("Right"), right_);
  form->addRow(tr("Up"), up_);
  form->addRow(note_);

  connect(view_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { refresh(); });
  connect(image_, &QLineEdit::editingFinished, this, [this] { setImage(image_->text()); });
  connect(browse_, &QPushButton::clicked, this, &ReferencePanel::browse);
  connect(remove_, &QPushButton::clicked, this, [this] { setImage({}); });
  connect(
      opacity_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
      [this](double value) { edit("opacity", [value](ReferenceImage& r) { r.opacity = value; }); });
  connect(height_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          [this](double value) {
            edit("height", [value](ReferenceImage& r) {
              r.height = value > 0 ? std::optional<double>(value) : std::nullopt;
            });
          });
  connect(right_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double value) {
    edit("right", [value](ReferenceImage& r) { r.offset[0] = value; });
  });
  connect(up_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double value) {
    edit("up", [value](ReferenceImage& r) { r.offset[1] = value; });
  });
  connect(document_, &Document::projectChanged, this, &ReferencePanel::refresh);
  refresh();
}

std::string ReferencePanel::currentView() const {
  return view_->currentData().toString().toStdString();
}

void ReferencePanel::refresh() {
  const ReferenceImage* reference = findReferenceImage(document_->project(), currentView());
  const ReferenceImage shown = reference ? *reference : ReferenceImage{};
  for (QWidget* widget : std::initializer_list<QWidget*>{opacity_, height_, right_, up_, remove_})
    widget->setEnabled(reference != nullptr);
  const QSignalBlocker b1(image_), b2(opacity_), b3(height_), b4(right_), b5(up_);
  if (!image_->hasFocus() || reference) image_->setText(QString::fromStdString(shown.image));
  opacity_->setValue(shown.opacity);
  height_->setValue(shown.height ? *shown.height : 0.0);
  right_->setValue(shown.offset[0]);
  up_->setValue(shown.offset[1]);
  const QString problem = images_->problem(currentView());
  note_->setText(
      !reference ? tr("No image for this view")
      : problem.isEmpty()
          ? tr("Shown behind the head in the %1 view").arg(QString::fromStdString(currentView()))
          : tr("Not shown: %1").arg(problem));
}

bool ReferencePanel::apply(const QString& text, const Project& after, const QString& mergeKey) {
  if (after == document_->project()) return true;
  try {
    document_->change(text, after, mergeKey);
    return true;
  } catch (const tuft::Error& e) {
    note_->setText(QString::fromStdString(e.what()));
    refresh();
    return false;
  }
}

void ReferencePanel::setImage(const QString& file) {
  const std::string view = currentView();
  const Project& project = document_->project();
  if (file.trimmed().isEmpty()) {
    apply(tr("Remove the %1 reference image").arg(QString::fromStdString(view)),
          removeReferenceImage(project, view));
    return;
  }
  ReferenceImage reference;
  if (const ReferenceImage* old = findReferenceImage(project, view)) reference = *old;
  reference.view = view;
  reference.image = file.toStdString();
  // A relative path is relative to the project's folder (or the current one, unsaved).
  Project one;
  one.references = {reference};
  reference.image =
      withAbsoluteReferencePaths(one, projectFolder(document_->path())).references[0].image;
  try {
    apply(tr("Set the %1 reference image").arg(QString::fromStdString(view)),
          setReferenceImage(project, reference));
  } catch (const tuft::Error& e) {
    note_->setText(QString::fromStdString(e.what()));
  }
}

void ReferencePanel::browse() {
  const QString file = QFileDialog::getOpenFileName(
      this, tr("Reference image for the %1 view").arg(QString::fromStdString(currentView())),
      QString(), tr("Pictures (*.png *.jpg *.jpeg);;All files (*)"));
  if (!file.isEmpty()) setImage(file);
}

void ReferencePanel::edit(const QString& key, const std::function<void(ReferenceImage&)>& change) {
  const std::string view = currentView();
  const ReferenceImage* old = findReferenceImage(document_->project(), view);
  if (!old) return;
  ReferenceImage reference = *old;
  change(reference);
  // A run of steps of one box is one undo step.
  apply(tr("Change the %1 reference image").arg(QString::fromStdString(view)),
        setReferenceImage(document_->project(), reference),
        "reference-" + key + "-" + QString::fromStdString(view));
}

// ---------------------------------------------------------------------------------------------

void MainWindow::buildReferences() {
  references_ = new ReferenceImages(document_, view_, this);
  connect(references_, &ReferenceImages::warning, this, &MainWindow::showStatus);
  auto* open = new QAction(tr("&Reference Images..."), this);
  open->setObjectName("reference-images");
  open->setStatusTip(tr("Pictures of the character behind the head in the front, back, side "
                        "and top views"));
  connect(open, &QAction::triggered, this, [this] {
    if (!referencePanel_) referencePanel_ = new ReferencePanel(document_, references_, this);
    referencePanel_->show();
    referencePanel_->raise();
  });
  for (QAction* entry : menuBar()->actions())
    if (entry->menu() && entry->text() == tr("&View")) {
      entry->menu()->addSeparator();
      entry->menu()->addAction(open);
    }
  addAction(open);
}

ReferencePanel* MainWindow::referencePanel() {
  if (!referencePanel_) referencePanel_ = new ReferencePanel(document_, references_, this);
  return referencePanel_;
}

} // namespace tuft::modeler
