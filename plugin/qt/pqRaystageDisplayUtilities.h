/**
 * @class   pqRaystageDisplayUtilities
 * @brief   What the Raystage Inspector's parts ask of a display: whether it is a
 *          Raystage one, its Raystage sub-proxy, its mapper in a builtin session,
 *          and its information properties as the rendering side has them.
 */
#ifndef pqRaystageDisplayUtilities_h
#define pqRaystageDisplayUtilities_h

class pqDataRepresentation;
class vtkRaystageMapper;
class vtkSMProxy;

class pqRaystageDisplayUtilities
{
public:
  /// The Raystage sub-proxy of a display whose Representation is Raystage, else nullptr.
  static vtkSMProxy* raystageSubProxy(pqDataRepresentation* display);

  /// The mapper of a Raystage display in a builtin session (the client-side object), else nullptr.
  static vtkRaystageMapper* localMapper(pqDataRepresentation* display);

  /// Whether the display's session is a client connected to a remote server.
  static bool isRemote(pqDataRepresentation* display);

  /**
   * Pulls an information property of the Raystage sub-proxy from the representation
   * that renders (the server's in client/server, where a plain
   * UpdatePropertyInformation would read the client's, which never renders).
   */
  static void pullRenderedInformation(vtkSMProxy* raystage, const char* name);
};

#endif
