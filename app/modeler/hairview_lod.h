#pragma once
//! \file hairview_lod.h
//! The coarse level of detail the 3D view draws while the camera moves and a full frame is
//! slower than VTK's desired update rate (HairView::frameStarting, docs/modeler.md "How an edit
//! stays interactive"): the same swept tufts with every other ring and every other vertex of
//! each ring, the root and tip apexes kept, so that the hairstyle keeps its shape and
//! colours at about a quarter of the triangles; and the head, decimated to about a quarter of
//! its triangles (the bundled mannequin's 38 000 would otherwise cost more than the coarse
//! hair).

#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

namespace tuft::modeler {

//! The coarse copy of a hair polydata made by hairToPolyData (+ the "Colors" array of
//! tuftColors): each tuft is found by its run of the TuftId point array and its ring size
//! (`sides`) by its root fan (the triangles of its first cell that share its first vertex);
//! every `ringStep`-th ring (the last one always) and every `sideStep`-th vertex of a ring
//! (at least 3) are kept. Points, Normals and Colors are copied; the result draws like the
//! hair with the same mapper settings. A tuft that is not a swept tube (no root fan) is copied
//! whole.
vtkSmartPointer<vtkPolyData> coarseHair(vtkPolyData* hair, int ringStep = 2, int sideStep = 2);

//! coarseHair as a VTK filter, so that the coarse copy is made only when the coarse mapper is
//! drawn after the hair changed (the pipeline's own modified times), never on an edit.
class CoarseHairFilter : public vtkPolyDataAlgorithm {
public:
  static CoarseHairFilter* New();
  vtkTypeMacro(CoarseHairFilter, vtkPolyDataAlgorithm)

      //! How many runs of the coarse copy were made (for the tests and the benchmark).
      int GetExecutions() const {
    return executions_;
  }

protected:
  CoarseHairFilter() = default;
  int RequestData(vtkInformation* request, vtkInformationVector** inputs,
                  vtkInformationVector* output) override;

private:
  int executions_ = 0;
};

//! The coarse head drawn with the coarse hair: the head's triangles decimated to about
//! `keep` of them by vtkQuadricDecimation (volume preserving, so that the hair's roots stay on
//! its surface to the eye), with point normals made again (vtkPolyDataNormals, no splitting),
//! so that it is lit like the full head. A head of fewer than kMinCoarseHeadTriangles
//! triangles, or one that is not all triangles, is drawn as it is.
vtkSmartPointer<vtkPolyData> coarseHead(vtkPolyData* head, double keep = 0.25);

//! Heads with fewer triangles than this are cheap enough to draw whole.
constexpr vtkIdType kMinCoarseHeadTriangles = 4000;

//! coarseHead as a VTK filter, for the same reason as CoarseHairFilter: the decimation runs
//! once per head (when the coarse head is first drawn after the head changed), never on an
//! edit of the hair or a frame.
class CoarseHeadFilter : public vtkPolyDataAlgorithm {
public:
  static CoarseHeadFilter* New();
  vtkTypeMacro(CoarseHeadFilter, vtkPolyDataAlgorithm)

      //! How many coarse heads were made (for the tests).
      int GetExecutions() const {
    return executions_;
  }

protected:
  CoarseHeadFilter() = default;
  int RequestData(vtkInformation* request, vtkInformationVector** inputs,
                  vtkInformationVector* output) override;

private:
  int executions_ = 0;
};

} // namespace tuft::modeler
