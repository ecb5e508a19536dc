#include "pqDevelopabilityBehaviors.h"

#include "pqActiveObjects.h"
#include "pqAnimationManager.h"
#include "pqAnimationScene.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPVApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqProgressManager.h"
#include "pqProgressWidget.h"
#include "pqRenderView.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqView.h"

#include "vtkDevelopabilityAlgorithm.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMRepresentationProxy.h"
#include "vtkSMSettings.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionPresets.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMViewProxy.h"

#include <QCoreApplication>
#include <QMouseEvent>
#include <QTimer>
#include <QToolButton>
#include <QWidget>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>
#include <vtk_jsoncpp.h>

namespace
{

/// The proxy name of @p source ("DevelopabilityFlow", …), or "" for none.
QString proxyName(pqPipelineSource* source)
{
  return source && source->getProxy() ? QString(source->getProxy()->GetXMLName()) : QString();
}

bool isDevelopability(pqPipelineSource* source)
{
  return proxyName(source).startsWith("Developability");
}

/// The progress bar of the main window (its abort button), if any.
pqProgressWidget* progressWidget()
{
  QWidget* main = pqCoreUtilities::mainWidget();
  return main ? main->findChild<pqProgressWidget*>() : nullptr;
}

/// Gives the representation @p proxy a solid cyan and thick tubes for its lines.
void styleAsSeams(vtkSMProxy* proxy)
{
  vtkSMPVRepresentationProxy::SetScalarColoring(proxy, nullptr, 0);
  const double cyan[3] = { 0.1, 0.85, 1.0 }; // against the energy's dark purple and orange
  vtkSMPropertyHelper(proxy, "AmbientColor").Set(cyan, 3);
  vtkSMPropertyHelper(proxy, "DiffuseColor").Set(cyan, 3);
  vtkSMPropertyHelper(proxy, "LineWidth").Set(4.0);
  if (proxy->GetProperty("RenderLinesAsTubes"))
  {
    vtkSMPropertyHelper(proxy, "RenderLinesAsTubes").Set(1);
  }
  proxy->UpdateVTKObjects();
}

/// The colour map settings ("array_lookup_tables.<array>.PVLookupTable") of an array: the
/// preset @p preset over [low, high], on a log scale when @p logScale (its control points
/// spread geometrically), fixed (no automatic rescaling), as JSON.
std::string lookupTableSetting(
  const char* array, const char* preset, double low, double high, bool logScale, int colorSpace)
{
  const Json::Value& value =
    vtkSMTransferFunctionPresets::GetInstance()->GetFirstPresetWithName(preset);
  const Json::Value& points = value["RGBPoints"];
  if (!points.isArray() || points.size() < 8 || points.size() % 4 != 0)
  {
    return std::string();
  }
  const double first = points[0].asDouble();
  const double last = points[points.size() - 4].asDouble();
  std::ostringstream json;
  json.precision(17);
  json << "\"" << array << "\": { \"PVLookupTable\": { \"RGBPoints\": [";
  for (Json::ArrayIndex k = 0; k < points.size(); k += 4)
  {
    const double t = last > first ? (points[k].asDouble() - first) / (last - first) : 0.0;
    const double x = logScale ? low * std::pow(high / low, t) : low + t * (high - low);
    json << (k ? ", " : "") << x << ", " << points[k + 1].asDouble() << ", "
         << points[k + 2].asDouble() << ", " << points[k + 3].asDouble();
  }
  json
    << "], \"UseLogScale\": " << (logScale ? 1 : 0) << ", \"ColorSpace\": " << colorSpace
    << ", \"AutomaticRescaleRangeMode\": -1, \"ScalarRangeInitialized\": 1, \"Discretize\": 0 } }";
  return json.str();
}

/// Default colour maps for the arrays the Developability filters colour by, below the user's
/// own settings (a colour map saved as the default for these names wins).
void installColourMapDefaults()
{
  // DevelopabilityEnergy (the flow's and the cut's colouring): zero on the flat pieces, about
  // 1e-3 … 1e-1 on the seams; on a log scale from 1e-6 the seams glow on a dark surface.
  const std::string energy =
    lookupTableSetting("DevelopabilityEnergy", "Inferno (matplotlib)", 1e-6, 0.1, true, /*Lab*/ 2);
  // LogConformalFactor (the flattening's scale error): diverging, ±1 % (the target is 0.5 %).
  const std::string scale =
    lookupTableSetting("LogConformalFactor", "Cool to Warm", -0.01, 0.01, false, /*Diverging*/ 3);
  if (energy.empty() || scale.empty())
  {
    return;
  }
  vtkSMSettings::GetInstance()->AddCollectionFromString(
    "{ \"array_lookup_tables\": { " + energy + ", " + scale + " } }", 0.5);
}

} // namespace

//-----------------------------------------------------------------------------
pqDevelopabilityBehaviors::pqDevelopabilityBehaviors(QObject* parent)
  : Superclass(parent)
{
}

//-----------------------------------------------------------------------------
pqDevelopabilityBehaviors::~pqDevelopabilityBehaviors() = default;

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::startup()
{
  pqApplicationCore* core = pqApplicationCore::instance();
  if (!core)
  {
    return;
  }
  installColourMapDefaults();
  pqProgressManager* progress = core->getProgressManager();
  QObject::connect(
    progress, &pqProgressManager::progress, this, &pqDevelopabilityBehaviors::onProgress);
  QObject::connect(progress, &pqProgressManager::progressEndEvent, this,
    &pqDevelopabilityBehaviors::onProgressEnd);
  QObject::connect(progress, &pqProgressManager::abort, this, &pqDevelopabilityBehaviors::onAbort);
  // ParaView's progress manager eats every click while progress is shown (in Qt 5 a click reaches
  // the application's event filters first addressed to the top-level window, not to the abort
  // button, so its non-blockable list does not help): this filter, installed after it and so
  // called before it, takes a press on the abort button while a Developability filter runs.
  QCoreApplication::instance()->installEventFilter(this);
  pqServerManagerModel* model = core->getServerManagerModel();
  QObject::connect(
    model, &pqServerManagerModel::sourceAdded, this, &pqDevelopabilityBehaviors::onSourceAdded);
  QObject::connect(
    model, &pqServerManagerModel::sourceRemoved, this, &pqDevelopabilityBehaviors::onSourceRemoved);
  for (pqPipelineSource* source : model->findItems<pqPipelineSource*>())
  {
    this->onSourceAdded(source);
  }
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::shutdown()
{
  this->enableAbort(false);
  if (QCoreApplication* application = QCoreApplication::instance())
  {
    application->removeEventFilter(this);
  }
  QObject::disconnect(this);
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::onProgress(const QString& message, int)
{
  // Only the builtin session: a pvserver cannot hear the client while it computes.
  pqServer* server = pqActiveObjects::instance().activeServer();
  if (!message.startsWith("Developability") || !server || server->isRemote())
  {
    return;
  }
  this->ProgressActive = true;
  if (!this->AbortEnabled)
  {
    this->enableAbort(true);
  }
  // Let a click on the abort button through, a few times per second (the progress manager
  // blocks every other click and key while progress is shown).
  if (!this->ProcessingEvents &&
    (!this->SinceEvents.isValid() || this->SinceEvents.elapsed() > 100))
  {
    // (Timers wait: actions deferred with whenIdle() and ParaView's delayed renders must not run
    // inside the filter's execution.)
    this->ProcessingEvents = true;
    QCoreApplication::processEvents(QEventLoop::X11ExcludeTimers);
    this->SinceEvents.restart();
    this->ProcessingEvents = false;
  }
}

//-----------------------------------------------------------------------------
bool pqDevelopabilityBehaviors::eventFilter(QObject* object, QEvent* event)
{
  if (this->AbortEnabled && this->AbortWidget && event->type() == QEvent::MouseButtonPress)
  {
    QToolButton* button = this->AbortWidget->abortButton();
    const QRect area(button->mapToGlobal(QPoint(0, 0)), button->size());
    if (button->isVisible() && button->isEnabled() &&
      area.contains(static_cast<QMouseEvent*>(event)->globalPos()))
    {
      this->onAbort();
      return true;
    }
  }
  return this->Superclass::eventFilter(object, event);
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::onProgressEnd()
{
  this->ProgressActive = false;
  if (this->AbortEnabled)
  {
    this->enableAbort(false);
  }
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::enableAbort(bool enable)
{
  this->AbortEnabled = enable;
  if (pqApplicationCore* core = pqApplicationCore::instance())
  {
    core->getProgressManager()->setEnableAbort(enable);
  }
  pqProgressWidget* widget = progressWidget();
  if (!widget)
  {
    return;
  }
  if (widget != this->AbortWidget)
  {
    // The main window's progress bar exists once the GUI is up (after startup()). The progress
    // manager eats clicks during progress, except on non-blockable objects.
    this->AbortWidget = widget;
    pqApplicationCore::instance()->getProgressManager()->addNonBlockableObject(
      widget->abortButton());
    QObject::connect(
      widget, &pqProgressWidget::abortPressed, this, &pqDevelopabilityBehaviors::onAbort);
  }
  widget->enableAbort(enable);
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::onAbort()
{
  // Builtin session: the filters compute in this process. Each one computing now returns the
  // best result so far.
  vtkDevelopabilityAlgorithm::AbortExecutingFilters();
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::onSourceAdded(pqPipelineSource* source)
{
  if (!isDevelopability(source))
  {
    return;
  }
  QObject::connect(source,
    static_cast<void (pqPipelineSource::*)(pqPipelineSource*)>(&pqPipelineSource::dataUpdated),
    this, &pqDevelopabilityBehaviors::onDataUpdated);
  QObject::connect(source, &pqPipelineSource::representationAdded, this,
    &pqDevelopabilityBehaviors::onRepresentationAdded);
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::onSourceRemoved(pqPipelineSource* source)
{
  this->OpenedSnapshots.remove(source);
  this->LayoutViews.remove(source);
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::onDataUpdated(pqPipelineSource* source)
{
  if (proxyName(source) != "DevelopabilityFlow")
  {
    return;
  }
  vtkSMSourceProxy* proxy = vtkSMSourceProxy::SafeDownCast(source->getProxy());
  if (vtkSMPropertyHelper(proxy, "SnapshotInterval").GetAsInt() <= 0)
  {
    return;
  }
  // Once per run of the flow (changing the time alone serves the stored snapshots, no run).
  proxy->UpdatePropertyInformation();
  const int runs = vtkSMPropertyHelper(proxy, "NumberOfFlowRuns").GetAsInt();
  if (this->OpenedSnapshots.value(source, -1) == runs)
  {
    return;
  }
  this->OpenedSnapshots[source] = runs;
  proxy->UpdatePipelineInformation(); // the time steps of this run
  vtkSMPropertyHelper steps(proxy, "TimestepValues");
  if (steps.GetNumberOfElements() == 0)
  {
    return;
  }
  const double result = steps.GetAsDouble(steps.GetNumberOfElements() - 1);
  pqAnimationScene* scene = pqPVApplicationCore::instance()->animationManager()->getActiveScene();
  if (!scene)
  {
    return;
  }
  scene->setAnimationTime(result);
  // The colour maps from the result, not from the input (time 0) they were first set up on.
  for (pqDataRepresentation* representation : source->getRepresentations(nullptr))
  {
    if (representation->isVisible())
    {
      if (auto* proxy = vtkSMRepresentationProxy::SafeDownCast(representation->getProxy()))
      {
        proxy->UpdatePipeline(result);
      }
      vtkSMPVRepresentationProxy::RescaleTransferFunctionToDataRange(
        representation->getProxy(), false, false);
    }
  }
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::onRepresentationAdded(
  pqPipelineSource* source, pqDataRepresentation* representation, int port)
{
  const QString name = proxyName(source);
  const bool layout = name == "DevelopabilityFlatten" && port == 1;
  const bool seams = name == "DevelopabilitySeamCut" && port == 1;
  if (!layout && !seams)
  {
    return;
  }
  // After Show() has finished with the representation (its view, visibility and default
  // colouring are set after this signal) and never inside a running pipeline: from the event
  // loop, once no Developability filter is computing.
  QPointer<pqPipelineSource> producer = source;
  QPointer<pqDataRepresentation> shown = representation;
  this->whenIdle(
    [this, producer, shown, layout]()
    {
      if (!producer || !shown)
      {
        return;
      }
      if (layout)
      {
        this->showLayoutInItsOwnView(producer, shown);
      }
      else
      {
        styleAsSeams(shown->getProxy());
        shown->renderViewEventually();
      }
    });
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::whenIdle(const std::function<void()>& action)
{
  QTimer::singleShot(this->ProgressActive ? 100 : 0, this,
    [this, action]()
    {
      if (this->ProgressActive)
      {
        this->whenIdle(action);
      }
      else
      {
        action();
      }
    });
}

//-----------------------------------------------------------------------------
void pqDevelopabilityBehaviors::showLayoutInItsOwnView(
  pqPipelineSource* source, pqDataRepresentation* representation)
{
  pqView* view = representation->getView();
  if (this->MovingLayout || !view || view == this->LayoutViews.value(source))
  {
    return;
  }
  vtkSMViewProxy* viewProxy = view->getViewProxy();
  vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(viewProxy);
  if (!layout || !qobject_cast<pqRenderView*>(view))
  {
    return; // a view of another kind, or outside any layout: leave it as the user chose
  }
  this->MovingLayout = true;
  pqView* layoutView = this->LayoutViews.value(source);
  if (!layoutView)
  {
    layoutView = pqApplicationCore::instance()->getObjectBuilder()->createView(
      pqRenderView::renderViewType(), source->getServer());
    this->LayoutViews[source] = layoutView;
    const int location = layout->GetViewLocation(viewProxy);
    const int first = location >= 0 ? layout->SplitHorizontal(location, 0.5) : -1;
    if (first < 0 || !layout->AssignView(first + 1, layoutView->getViewProxy()))
    {
      layout->AssignViewToAnyCell(layoutView->getViewProxy(), 0);
    }
    // The layout lies in the plane z = 0: look down −Z, pan and zoom only.
    vtkSMProxy* layoutProxy = layoutView->getViewProxy();
    vtkSMPropertyHelper(layoutProxy, "InteractionMode").Set(1); // 2D
    vtkSMPropertyHelper(layoutProxy, "OrientationAxesVisibility").Set(0);
    const double position[3] = { 0.0, 0.0, 1.0 }, focus[3] = { 0.0, 0.0, 0.0 },
                 up[3] = { 0.0, 1.0, 0.0 };
    vtkSMPropertyHelper(layoutProxy, "CameraPosition").Set(position, 3);
    vtkSMPropertyHelper(layoutProxy, "CameraFocalPoint").Set(focus, 3);
    vtkSMPropertyHelper(layoutProxy, "CameraViewUp").Set(up, 3);
    layoutProxy->UpdateVTKObjects();
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  auto* producer = vtkSMSourceProxy::SafeDownCast(source->getProxy());
  controller->Hide(producer, 1, viewProxy);
  vtkSMProxy* shown = controller->Show(producer, 1, layoutView->getViewProxy());
  if (shown)
  {
    // The scale error of the flattening (±1 %, the colour map installed above).
    vtkSMPVRepresentationProxy::SetScalarColoring(
      shown, "LogConformalFactor", vtkDataObject::POINT);
    vtkSMPVRepresentationProxy::SetScalarBarVisibility(shown, layoutView->getViewProxy(), true);
    shown->UpdateVTKObjects();
  }
  if (auto* renderView = vtkSMRenderViewProxy::SafeDownCast(layoutView->getViewProxy()))
  {
    renderView->ResetCamera();
  }
  // The 3D view was framed with the layout beside the mesh (ParaView shows every output port on
  // Apply): frame the mesh alone.
  if (auto* renderView = vtkSMRenderViewProxy::SafeDownCast(viewProxy))
  {
    renderView->ResetCamera();
  }
  layoutView->render();
  view->render();
  this->MovingLayout = false;
}
