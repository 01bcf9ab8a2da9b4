/**
 * @class   pqRaystageShaderView
 * @brief   The Raystage Inspector's "Shader" tab: the assembled fragment shader of
 *          a Raystage display with its module boundaries highlighted, and the last
 *          compile error its mapper reported.
 *
 * The lines "//RAYSTAGE::<Slot>: <file>" and "//RAYSTAGE::ResumeSkeleton" with
 * which the composer bounds each module are shown bold and tinted. In a builtin
 * session the view observes the mapper's ErrorEvent (passing each message on to
 * the output window) and keeps the last one about a compile; it is shown at the
 * next refresh.
 */
#ifndef pqRaystageShaderView_h
#define pqRaystageShaderView_h

#include <QWidget>

#include <memory>

class vtkObject;
class vtkRaystageMapper;
class vtkSMProxy;

class pqRaystageShaderView : public QWidget
{
  Q_OBJECT
  typedef QWidget Superclass;

public:
  explicit pqRaystageShaderView(QWidget* parent = nullptr);
  ~pqRaystageShaderView() override;

  /// Moves the ErrorEvent observer (the compile log) to `mapper` (nullptr: none).
  void observeMapper(vtkRaystageMapper* mapper);

  /// Shows the FragmentShaderSource of a Raystage sub-proxy (nullptr: kept) and the last compile error.
  void refresh(vtkSMProxy* raystage);

private:
  Q_DISABLE_COPY(pqRaystageShaderView)

  void onMapperError(vtkObject* caller, unsigned long event, void* data);

  struct pqInternals;
  std::unique_ptr<pqInternals> Internals;
};

#endif
