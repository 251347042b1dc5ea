#pragma once
//! \file progress.h
//! Long operations (opening a big project, exporting, baking) run on a worker thread while
//! the window shows a progress dialog, so that the window keeps painting and the user sees
//! that something is happening.

#include <QString>

#include <functional>

class QWidget;

namespace tuft::modeler {

//! Runs `work` on a worker thread; when it takes longer than half a second a modal, busy
//! progress dialog titled `label` is shown until it ends. Exceptions from `work` are passed
//! on to the caller. `work` must not touch widgets or render.
void runWithProgress(QWidget* parent, const QString& label, const std::function<void()>& work);

} // namespace tuft::modeler
