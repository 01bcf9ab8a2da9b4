#include "pqRaystageShaderView.h"

#include "pqRaystageDisplayUtilities.h"

#include "vtkRaystageMapper.h"

#include "vtkCommand.h"
#include "vtkOutputWindow.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkWeakPointer.h"

#include <QLabel>
#include <QPlainTextEdit>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>
#include <QVBoxLayout>

namespace
{
/// Bold, tinted lines where the composer put a module in or resumed the skeleton.
class ModuleBoundaryHighlighter : public QSyntaxHighlighter
{
public:
  explicit ModuleBoundaryHighlighter(QTextDocument* document)
    : QSyntaxHighlighter(document)
  {
    this->Boundary.setFontWeight(QFont::Bold);
    this->Boundary.setForeground(QColor(20, 90, 200));
    this->Boundary.setBackground(QColor(225, 235, 250));
  }

protected:
  void highlightBlock(const QString& text) override
  {
    if (text.startsWith("//RAYSTAGE::"))
    {
      this->setFormat(0, text.size(), this->Boundary);
    }
  }

private:
  QTextCharFormat Boundary;
};
} // namespace

struct pqRaystageShaderView::pqInternals
{
  vtkWeakPointer<vtkRaystageMapper> ObservedMapper;
  unsigned long ErrorObserver = 0;
  QString LastCompileError;
  QPlainTextEdit* ShaderSource = nullptr;
  QPlainTextEdit* CompileLog = nullptr;
};

pqRaystageShaderView::pqRaystageShaderView(QWidget* parent)
  : Superclass(parent)
  , Internals(new pqInternals())
{
  pqInternals& d = *this->Internals;
  QVBoxLayout* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel("Assembled fragment shader (module boundaries highlighted)", this));
  d.ShaderSource = new QPlainTextEdit(this);
  d.ShaderSource->setObjectName("ShaderSource");
  d.ShaderSource->setReadOnly(true);
  d.ShaderSource->setLineWrapMode(QPlainTextEdit::NoWrap);
  d.ShaderSource->setFont(QFont("Monospace", 8));
  new ModuleBoundaryHighlighter(d.ShaderSource->document());
  layout->addWidget(d.ShaderSource, 3);
  layout->addWidget(new QLabel("Last compile error", this));
  d.CompileLog = new QPlainTextEdit(this);
  d.CompileLog->setObjectName("CompileLog");
  d.CompileLog->setReadOnly(true);
  d.CompileLog->setPlainText("(none)");
  layout->addWidget(d.CompileLog, 1);
}

pqRaystageShaderView::~pqRaystageShaderView()
{
  this->observeMapper(nullptr);
}

void pqRaystageShaderView::observeMapper(vtkRaystageMapper* mapper)
{
  pqInternals& d = *this->Internals;
  if (d.ObservedMapper && d.ErrorObserver)
  {
    d.ObservedMapper->RemoveObserver(d.ErrorObserver);
  }
  d.ObservedMapper = mapper;
  d.ErrorObserver = mapper
    ? mapper->AddObserver(vtkCommand::ErrorEvent, this, &pqRaystageShaderView::onMapperError)
    : 0;
}

void pqRaystageShaderView::onMapperError(vtkObject*, unsigned long, void* data)
{
  const char* message = static_cast<const char*>(data);
  // Observing ErrorEvent keeps the message from the output window: pass it on.
  vtkOutputWindowDisplayErrorText(message ? message : "");
  if (message && QString(message).contains("compile"))
  {
    this->Internals->LastCompileError = message;
  }
}

void pqRaystageShaderView::refresh(vtkSMProxy* raystage)
{
  pqInternals& d = *this->Internals;
  if (raystage && raystage->GetProperty("FragmentShaderSource"))
  {
    pqRaystageDisplayUtilities::pullRenderedInformation(raystage, "FragmentShaderSource");
    const QString source = vtkSMPropertyHelper(raystage, "FragmentShaderSource").GetAsString();
    if (source != d.ShaderSource->toPlainText())
    {
      d.ShaderSource->setPlainText(source);
    }
  }
  d.CompileLog->setPlainText(d.LastCompileError.isEmpty() ? "(none)" : d.LastCompileError);
}
