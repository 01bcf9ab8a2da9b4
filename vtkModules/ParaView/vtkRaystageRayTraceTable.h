/**
 * @class   vtkRaystageRayTraceTable
 * @brief   The GPU ray trace of one pixel as a pipeline table: a source whose
 *          input is the CSV text of vtkRaystageVolumeRepresentation::GetLastRayTrace.
 *
 * ParaView source "Raystage Ray Trace" (xml/RaystageRayTrace.xml). TraceText is
 * the text of the Raystage display's LastRayTrace information property: a
 * header row of column names, one comma-separated row of numbers per sample,
 * then one "# name=value" line per field (EndReason, StepsSkipped, FinalRGBA,
 * ...). The output is a vtkTable with one vtkDoubleArray column per header
 * name, a row per sample in ray order (the mapper's own table,
 * vtkRaystageMapper::GetLastRayTrace, to the nine significant digits of the
 * text), and the fields as field data: a vtkDoubleArray with one component per
 * space-separated number, or a vtkStringArray when a value is not numeric
 * (EndReason). SpreadSheet and Line Chart views show it as any table.
 *
 * Empty text gives an empty table (no trace yet). Malformed text (a row with
 * another number of values than the header has names, a value that is not a
 * number, a field line without "=") is reported with vtkErrorMacro naming the
 * line, and the output is an empty table.
 *
 * @sa vtkRaystageVolumeRepresentation::TracePixel
 */
#ifndef vtkRaystageRayTraceTable_h
#define vtkRaystageRayTraceTable_h

#include "RaystageParaViewModule.h" // for export macro
#include "vtkTableAlgorithm.h"

#include <string> // for std::string

class vtkTable;

class RAYSTAGEPARAVIEW_EXPORT vtkRaystageRayTraceTable : public vtkTableAlgorithm
{
public:
  static vtkRaystageRayTraceTable* New();
  vtkTypeMacro(vtkRaystageRayTraceTable, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The ray trace as CSV, as the representation's GetLastRayTrace returns it.
  void SetTraceText(const char* text);
  const char* GetTraceText() const { return this->TraceText.c_str(); }
  ///@}

  /**
   * Parses `text` into `table` (cleared first). Returns false and sets `error`
   * (naming the line) when the text is malformed; the table is then empty.
   */
  static bool ParseTrace(const std::string& text, vtkTable* table, std::string& error);

protected:
  vtkRaystageRayTraceTable();
  ~vtkRaystageRayTraceTable() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string TraceText;

private:
  vtkRaystageRayTraceTable(const vtkRaystageRayTraceTable&) = delete;
  void operator=(const vtkRaystageRayTraceTable&) = delete;
};

#endif
