#ifndef pqDevelopabilityBehaviors_h
#define pqDevelopabilityBehaviors_h

/**
 * @class pqDevelopabilityBehaviors
 * @brief What the ParaView GUI does for the Developability filters beyond their XML (the
 * plugin's auto-start component; pvpython and pvserver do not load it).
 *
 * - Abort (builtin session): while a Developability filter runs, the progress bar's abort button
 *   is enabled and the GUI's events are processed a few times per second, so that a click on it
 *   reaches the filter (ParaView 5.11 does neither for filters); the click sets AbortExecute on
 *   the filters, which return the best result so far. On a pvserver the server cannot hear the
 *   client while it computes, so there is no abort.
 * - Snapshots open on the result: when a Developability Flow with time steps (SnapshotInterval)
 *   has run (with new properties; scrubbing only serves its snapshots), the animation time goes
 *   to its last time step (the result) and the colour maps of its representations are rescaled
 *   to it.
 * - Flatten's layout (output port 1) opens in a render view of its own beside the 3D view: 2D
 *   interaction, looking down −Z.
 * - Seam Cut's seams (output port 1) show as thick cyan tubes.
 * - Colour maps: DevelopabilityEnergy (the flow's and the cut's colouring) on a log scale,
 *   LogConformalFactor (the layout's) diverging over ±1 %, below the user's own defaults.
 */

#include <QElapsedTimer>

#include <QMap>
#include <QObject>
#include <QPointer>
#include <functional>

class pqDataRepresentation;
class pqPipelineSource;
class pqProgressWidget;
class pqView;

class pqDevelopabilityBehaviors : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  explicit pqDevelopabilityBehaviors(QObject* parent = nullptr);
  ~pqDevelopabilityBehaviors() override;

  /// Called when the plugin is loaded into the GUI, and when it unloads.
  void startup();
  void shutdown();

protected:
  /// Takes a press on the abort button while a Developability filter runs.
  bool eventFilter(QObject* object, QEvent* event) override;

private Q_SLOTS:
  void onProgress(const QString& message, int value);
  void onProgressEnd();
  void onAbort();
  void onSourceAdded(pqPipelineSource* source);
  void onSourceRemoved(pqPipelineSource* source);
  void onDataUpdated(pqPipelineSource* source);
  void onRepresentationAdded(
    pqPipelineSource* source, pqDataRepresentation* representation, int port);

private:
  void enableAbort(bool enable);
  /// Runs @p action from the event loop once no Developability filter is computing.
  void whenIdle(const std::function<void()>& action);
  void showLayoutInItsOwnView(pqPipelineSource* source, pqDataRepresentation* representation);

  bool AbortEnabled = false;
  bool ProgressActive = false;
  QPointer<pqProgressWidget> AbortWidget;
  bool ProcessingEvents = false;
  QElapsedTimer SinceEvents;
  /// Per Flow: its NumberOfFlowRuns when its snapshots were last opened.
  QMap<pqPipelineSource*, int> OpenedSnapshots;
  /// Per Flatten: the render view of its layout.
  QMap<pqPipelineSource*, QPointer<pqView>> LayoutViews;
  bool MovingLayout = false;
};

#endif
