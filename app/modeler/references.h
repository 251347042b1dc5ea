#pragma once
//! \file references.h
//! The modeler's reference images (tuft/references.h, docs/modeler.md "Reference images"):
//! each image of the project drawn as a textured plane behind the head, facing its standard
//! view and shown while the camera looks along that view's axis (within
//! kReferenceViewDegrees), and the Reference Images dialog that adds, replaces and removes
//! them and sets their opacity, height and offset, each change one undo step.
//!
//! Images are read with the project's PNG reader (tuft::vtk::readPng, libpng under its error
//! handling) or vtkJPEGReader; a missing or unreadable file is a warning (the warning
//! signal; the main window shows it in the status bar and on stderr), never an error: the
//! project opens and its other images are shown.

#include "tuft/project.h"
#include "tuft/references.h"

#include <QDialog>
#include <QObject>
#include <QString>

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <map>
#include <string>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class vtkCallbackCommand;

namespace tuft::modeler {

class Document;
class HairView;

//! How far (degrees) the camera may turn away from a view's axis with its image still shown.
constexpr double kReferenceViewDegrees = 30.0;

//! A picture read for a reference image: the image, or why there is none.
struct ReferencePicture {
  vtkSmartPointer<vtkImageData> image; //!< RGB or RGBA, unsigned char; null when unreadable
  QString problem;                     //!< why it could not be read (empty when read)
};

//! Reads a PNG or JPEG file (told by its first bytes) for a reference image; never throws.
ReferencePicture readReferencePicture(const std::string& path);

//! The reference images of the document, in the view.
class ReferenceImages : public QObject {
  Q_OBJECT
public:
  ReferenceImages(Document* document, HairView* view, QObject* parent = nullptr);
  ~ReferenceImages() override;

  //! The plane of the image for `view`; null when the project has none or it cannot be read.
  vtkActor* actor(const std::string& view) const;
  //! Whether the image for `view` is drawn in the current camera (as of the last render).
  bool shown(const std::string& view) const;
  //! The last warning given (an image that could not be read).
  const QString& lastWarning() const { return lastWarning_; }
  //! Why the image for `view` could not be read; empty when it was (or there is none).
  QString problem(const std::string& view) const;

signals:
  //! An image of the project could not be read ("Reference image <file>: <why>").
  void warning(const QString& message);

private:
  struct Plane {
    ReferenceImage reference;
    vtkSmartPointer<vtkActor> actor;
    QString problem;
  };
  //! The planes made anew for the project's references (images read once per file and
  //! modification time), warnings for the files that cannot be read.
  void update();
  //! Shows each plane when the camera looks along its view (a renderer StartEvent).
  void updateVisibility();
  static void onStart(vtkObject*, unsigned long, void* self, void*);

  Document* document_;
  HairView* view_;
  std::map<std::string, Plane> planes_; // by view
  struct Cached {
    qint64 modified = 0;
    qint64 size = -1;
    ReferencePicture picture;
  };
  std::map<std::string, Cached> cache_; // by file
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkCallbackCommand> observer_;
  unsigned long observerTag_ = 0;
  QString lastWarning_;
};

//! The Reference Images dialog (View > Reference Images...): a view, its image file (typed
//! and committed with Enter, or chosen with Browse...), Remove, opacity, height (0: the
//! head's height) and the offset of the picture's centre.
class ReferencePanel : public QDialog {
  Q_OBJECT
public:
  ReferencePanel(Document* document, ReferenceImages* images, QWidget* parent = nullptr);

  QComboBox* viewBox() const { return view_; }
  QLineEdit* imageEdit() const { return image_; }
  QPushButton* removeButton() const { return remove_; }
  QDoubleSpinBox* opacityBox() const { return opacity_; }
  QDoubleSpinBox* heightBox() const { return height_; }
  QDoubleSpinBox* rightBox() const { return right_; }
  QDoubleSpinBox* upBox() const { return up_; }
  QLabel* note() const { return note_; }
  //! The view chosen in the dialog.
  std::string currentView() const;

private:
  void refresh();
  void setImage(const QString& file);
  void browse();
  void edit(const QString& key, const std::function<void(ReferenceImage&)>& change);
  bool apply(const QString& text, const Project& after, const QString& mergeKey = {});

  Document* document_;
  ReferenceImages* images_;
  QComboBox* view_;
  QLineEdit* image_;
  QPushButton* browse_;
  QPushButton* remove_;
  QDoubleSpinBox* opacity_;
  QDoubleSpinBox* height_;
  QDoubleSpinBox* right_;
  QDoubleSpinBox* up_;
  QLabel* note_;
};

} // namespace tuft::modeler
