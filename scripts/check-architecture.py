#!/usr/bin/env python3
"""Raystage's architecture guard: the rules that keep the code base in its shape.

Checks over a source tree (ctest runs it as style.Architecture):
 1. file length: no .cxx file under vtkModules/ or plugin/ over 800 lines; a file
    that long holds the work of several classes.
 2. data members: no class or struct (.h, .cxx under vtkModules/, plugin/,
    libraries/) with more than 30 non-static data members at its own top level
    (methods, using/typedefs, nested types, friends, enumerators and static
    members do not count); a class with that much state does several jobs.
 3. function length: no function body over 60 lines under vtkModules/, plugin/,
    libraries/, bench/, examples/ or testing/ (check-function-length.py's rule).
 4. module names: a GLSL module is named once, in the records' table
    (BuiltInModules() of vtkRaystageModules.cxx). Elsewhere in vtkModules/ and
    plugin/ C++: (a) no FindByName( with a literal name, whether written in the
    call, held by a const char* / std::string constant of the file or returned
    by a function whose body is `return "...";`; (b) no `Name == "..."`,
    `Name != "..."` or `"..." == ...Name`; (c) no string literal whose whole
    content is a module's Name (comments and NAME_LITERAL_ALLOWLIST excepted).
    Code that names modules by strings breaks silently when a module is renamed.
 5. includes: no cycle between classes (a class = its .h and .cxx) through the
    project's own #include "X.h" under vtkModules/, libraries/ and plugin/; and
    the layering: libraries/Core and libraries/Images include no VTK header and
    no vtkModules/ header, vtkModules/ nothing of libraries/Toolkit, libraries/
    and vtkModules/ nothing of testing/, bench/ or plugin/.
 6. shader folders: every shaders/<slot>/*.glsl is the File of exactly one
    record, every record's File exists, and no record lives in shaders/parts/ or
    shaders/passes/ (they hold included parts and other programs, no modules).

The C++ is read heuristically (comments and literals are lexed out, a class body
is cut into its top-level declarations at ';' and blocks), tuned on this code
base's VTK layout. One line per violation (file:line: what, the number and the
limit) and exit status 1; a one-line summary and 0 when clean.

Usage: check-architecture.py [SOURCE_DIR]   (default: the checkout holding this script)
       check-architecture.py --self-test    (a temporary tree, one violation of each kind)
"""
import bisect
import collections
import importlib.util
import pathlib
import re
import sys
import tempfile

FILE_LINES = 800
DATA_MEMBERS = 30
FUNCTION_LINES = 60

LENGTH_FOLDERS = ("vtkModules", "plugin")
CLASS_FOLDERS = ("vtkModules", "plugin", "libraries")
FUNCTION_FOLDERS = ("vtkModules", "plugin", "libraries", "bench", "examples", "testing")
NAME_FOLDERS = ("vtkModules", "plugin")
CYCLE_FOLDERS = ("vtkModules", "libraries", "plugin")
HEADER_FOLDERS = ("vtkModules", "libraries", "plugin", "testing", "bench", "examples")

RECORDS_FILE = "vtkModules/Rendering/vtkRaystageModules.cxx"
SLOT_FOLDERS = ("raystart", "gradient", "classification", "shading", "compositing", "output",
  "skipping", "statistics", "entryexit")
NON_MODULE_FOLDERS = ("parts", "passes")

# Literals that are a module's Name by coincidence only: (file, literal, text its line
# must contain, why). Keep it short; a real module lookup never belongs here.
NAME_LITERAL_ALLOWLIST = (
  ("vtkModules/Rendering/vtkRaystageModules.cxx", "Statistics", '"Skipping", "Statistics"',
    "SlotName()'s table: the name of the Statistics slot, not the Output module"),
  ("plugin/qt/pqRaystageInspector.cxx", "Depth", "Channel->addItems(",
    "the inspector's image channel (StageView's channel names), not the Output module"),
)

# Classes allowed over DATA_MEMBERS: none today (vtkRaystageFrameStatistics has 20).
DATA_MEMBER_ALLOWLIST = {}

CXX_SUFFIXES = (".h", ".hpp", ".cxx", ".cpp", ".txx", ".h.in", ".cxx.in")
CHECKS = ("file length", "data members", "function length", "module names", "includes",
  "shader folders")

Violation = collections.namedtuple("Violation", "check path line message")
Record = collections.namedtuple("Record", "name file line")


# ---------------------------------------------------------------- reading C++


def blank(chars, start, end):
    """Spaces for chars[start:end], newlines kept (offsets and lines do not move)."""
    for k in range(start, end):
        if chars[k] != "\n":
            chars[k] = " "


def token_before(text, i):
    """The identifier or number that ends just before text[i]."""
    j = i
    while j > 0 and (text[j - 1].isalnum() or text[j - 1] in "_.'"):
        j -= 1
    return text[j:i]


def end_of_literal(text, i):
    """(end, content start, content end) of the string or char literal at text[i]."""
    if text[i] == '"' and token_before(text, i) in ("R", "u8R", "uR", "UR", "LR"):
        open_paren = text.find("(", i)
        closing = ")" + text[i + 1:open_paren] + '"'
        close = text.find(closing, open_paren)
        close = len(text) - len(closing) if close < 0 else close
        return close + len(closing), open_paren + 1, close
    j = i + 1
    while j < len(text) and text[j] != text[i] and text[j] != "\n":
        j += 2 if text[j] == "\\" else 1
    return min(j + 1, len(text)), i + 1, min(j, len(text))


def lex(text):
    """(code, literals): the text with comments blanked and the contents of string and
    char literals blanked (quotes kept), and [(offset, content)] of its string literals."""
    chars, literals, i = list(text), [], 0
    while i < len(text):
        if text.startswith("//", i) or text.startswith("/*", i):
            line_comment = text[i + 1] == "/"
            end = text.find("\n" if line_comment else "*/", i + 2)
            end = len(text) if end < 0 else end + (0 if line_comment else 2)
            blank(chars, i, end)
            i = end
        elif text[i] == "'" and token_before(text, i)[:1].isdigit():
            i += 1  # a digit separator (1'000)
        elif text[i] in "\"'":
            end, start, stop = end_of_literal(text, i)
            if text[i] == '"':
                literals.append((i, text[start:stop]))
            blank(chars, start, stop)
            i = end
        else:
            i += 1
    return "".join(chars), literals


# Preprocessor lines (with their continuations) and bare macro lines such as
# Q_OBJECT, which have no ';' and would run into the next declaration.
DIRECTIVE = re.compile(r"^[ \t]*#(?:[^\n]*\\\n)*[^\n]*", re.M)
BARE_MACRO = re.compile(r"^[ \t]*(?:[A-Z][A-Z0-9_]*|\w+Macro)[ \t]*(?:\([^;\n]*\))?[ \t]*$", re.M)


class Source:
    """A C++ file: its text, its lexed code, its string literals and a line finder."""

    def __init__(self, root, path):
        self.rel = path.relative_to(root).as_posix()
        self.text = path.read_text(errors="replace")
        self.code, self.literals = lex(self.text)
        self.lines = self.text.splitlines()
        self.newlines = [m.start() for m in re.finditer("\n", self.text)]
        self.declarations = BARE_MACRO.sub(lambda m: " " * len(m.group()),
          DIRECTIVE.sub(lambda m: re.sub(r"[^\n]", " ", m.group()), self.code))

    def line(self, offset):
        return bisect.bisect_left(self.newlines, offset) + 1

    def literals_in(self, start, end):
        return [content for offset, content in self.literals if start <= offset < end]


SOURCES = {}


def load(root, path):
    """The file as a Source, read once."""
    if path not in SOURCES:
        SOURCES[path] = Source(root, path)
    return SOURCES[path]


def cxx_sources(root, folders):
    """The C++ files under the folders of root."""
    for folder in folders:
        if (root / folder).is_dir():
            for path in sorted((root / folder).rglob("*")):
                if path.is_file() and path.name.endswith(CXX_SUFFIXES):
                    yield load(root, path)


def matching(code, open_index):
    """The index of the bracket that closes code[open_index] ('{', '(' or '[')."""
    opener = code[open_index]
    closer = {"{": "}", "(": ")", "[": "]"}[opener]
    depth = 0
    for k in range(open_index, len(code)):
        if code[k] == opener:
            depth += 1
        elif code[k] == closer:
            depth -= 1
            if depth == 0:
                return k
    return len(code) - 1


def split_top_level(text, separator=","):
    """Pieces of text between separators outside (), [], {} and (outside
    initialisers) template brackets; initialisers ('= ...') dropped."""
    pieces, current, depth, angle, initialiser = [], [], 0, 0, False
    for c in text:
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif depth == 0 and not initialiser and c in "<>":
            angle = angle + 1 if c == "<" else max(angle - 1, 0)
        elif depth == 0 and angle == 0 and c == "=" and separator == ",":
            initialiser = True
        elif depth == 0 and angle == 0 and c == separator:
            pieces.append("".join(current).strip())
            current, initialiser = [], False
            continue
        if not initialiser:
            current.append(c)
    pieces.append("".join(current).strip())
    return pieces


# ---------------------------------------------------------------- 1. file length


def check_file_lengths(root):
    found = []
    for src in cxx_sources(root, LENGTH_FOLDERS):
        if src.rel.endswith(".cxx") and len(src.lines) > FILE_LINES:
            found.append(Violation("file length", src.rel, 1,
              f"file length: {len(src.lines)} lines (limit {FILE_LINES})"))
    return found


# ---------------------------------------------------------------- 2. data members

CLASS_HEAD = re.compile(r"\b(class|struct)\s+(?:[A-Z][A-Z0-9_]*\s+)?(\w+(?:::\w+)*)\s*(?:final\s*)?"
  r"(?::(?!:)[^;{}()]*)?\{")
ACCESS = re.compile(r"^\s*(?:(?:public|protected|private)(?:\s+(?:slots|Q_SLOTS))?|signals|Q_SIGNALS)"
  r"\s*:(?!:)")
NOT_MEMBERS = re.compile(r"^(?:using|typedef|friend|template|static_assert)\b|\bstatic\b")
FORWARD_DECLARATION = re.compile(r"^(?:enum\s+)?(?:class|struct|union|enum)\s+[\w:]+(?:\s*:\s*[\w:]+)?$")
FUNCTION_POINTER = re.compile(r"\(\s*(?:\w+\s*::\s*)*\*\s*\w+\s*\)\s*\(")


def strip_access(statement):
    """The declaration without the access specifiers and attributes before it."""
    while True:
        m = ACCESS.match(statement)
        if not m:
            break
        statement = statement[m.end():]
    statement = re.sub(r"\[\[.*?\]\]|\balignas\s*\([^)]*\)", " ", statement)
    return " ".join(statement.split())


def is_function(declarator):
    """A function (declaration or head of a body), not a function-pointer member."""
    if re.search(r"\boperator\b", declarator):
        return True
    if FUNCTION_POINTER.search(declarator):
        return False
    angle = 0
    for c in declarator:
        if c in "<>":
            angle = angle + 1 if c == "<" else max(angle - 1, 0)
        elif c == "(" and angle == 0:
            return True
        elif c == "=" and angle == 0:
            return False
    return False


def top_level_declarations(body):
    """A class body cut into its top-level declarations: the text before each ';', with
    each nested block replaced by '{}'; a function with a body ends at its block."""
    statements, start, i = [], 0, 0
    pieces = []
    while i < len(body):
        c = body[i]
        if c == ";":
            statements.append("".join(pieces) + body[start:i])
            pieces, start = [], i + 1
        elif c == "{":
            head = "".join(pieces) + body[start:i]
            end = matching(body, i)
            if not head.strip() or is_function(strip_access(head)):
                statements.append(head)
                pieces = []
            else:
                pieces = [head, "{}"]  # a brace initialiser or a nested type's body
            i, start = end, end + 1
        i += 1
    return statements


def data_members_in(statement):
    """How many non-static data members one top-level declaration declares."""
    s = strip_access(statement)
    if not s or NOT_MEMBERS.search(s):
        return 0
    if re.match(r"(?:class|struct|union|enum)\b", s):
        if "{}" not in s:
            return 0 if FORWARD_DECLARATION.match(s) else 1
        s = s[s.rindex("{}") + 2:]  # declarators after a nested type: struct {...} A, B;
        return len([d for d in split_top_level(s) if d])
    declarators = split_top_level(s)
    if is_function(declarators[0]):
        return 0
    return len([d for d in declarators if d])


def classes_in(src):
    """(name, line, data members) of every class and struct defined in a file."""
    code = src.declarations
    for m in CLASS_HEAD.finditer(code):
        if re.search(r"\benum\s*$", code[:m.start()]):
            continue
        body = code[m.end():matching(code, m.end() - 1)]
        count = sum(data_members_in(s) for s in top_level_declarations(body))
        yield m.group(2), src.line(m.start()), count


def check_data_members(root):
    found = []
    for src in cxx_sources(root, CLASS_FOLDERS):
        for name, line, count in classes_in(src):
            limit = DATA_MEMBER_ALLOWLIST.get(name, DATA_MEMBERS)
            if count > limit:
                found.append(Violation("data members", src.rel, line,
                  f"class {name}: {count} data members (limit {limit})"))
    return found


# ---------------------------------------------------------------- 3. function length


def function_length_script():
    """check-function-length.py, imported (its name has dashes)."""
    path = pathlib.Path(__file__).resolve().parent / "check-function-length.py"
    spec = importlib.util.spec_from_file_location("check_function_length", path)
    module = importlib.util.module_from_spec(spec)
    sys.dont_write_bytecode = True
    spec.loader.exec_module(module)
    return module


def check_function_lengths(root):
    script = function_length_script()
    folders = [root / f for f in FUNCTION_FOLDERS if (root / f).is_dir()]
    found = []
    for path, line, length, head in script.find_long_functions(folders, FUNCTION_LINES):
        found.append(Violation("function length", path.relative_to(root).as_posix(), line,
          f"function length: {length} lines (limit {FUNCTION_LINES}): {head}"))
    return found


# ---------------------------------------------------------------- 4. module names

# The records' table: BuiltInModules() and the functions that make its parts,
# each returning std::deque<vtkRaystageModule>.
TABLE_HEAD = re.compile(r"std::deque<vtkRaystageModule>\s+\w+\s*\(\s*\)\s*\{")
CONSTANT = re.compile(r"\b(?:constexpr|const)\s+(?:const\s+)?(?:char\s*\*\s*(?:const\s+)?|char\s+"
  r"|std::string(?:_view)?\s+)(\w+)\s*(?:\[\s*\w*\s*\])?\s*=\s*([^;]*);")
RETURNS_LITERAL = re.compile(r"\b(\w+)\s*\([^;{}()]*\)\s*(?:const\s*)?(?:noexcept\s*)?"
  r"(?:override\s*)?(?:final\s*)?\{\s*return\s+(\"[^\"\n]*\")\s*;\s*\}")
COMPARISON = re.compile(r"\bName\s*[!=]=\s*\"|\"\s*[!=]=\s*[\w.:>\[\]()-]*?\bName\b")
KEYWORDS = ("if", "while", "for", "switch", "catch", "return")


def table_span(src):
    """(start, end) of the records' table (BuiltInModules() and its parts) in its file; else None."""
    heads = list(TABLE_HEAD.finditer(src.code)) if src.rel == RECORDS_FILE else []
    if not heads:
        return None
    return (heads[0].end(), max(matching(src.code, m.end() - 1) for m in heads))


def parse_records(root):
    """The records of BuiltInModules(): each "Name", "folder/file" pair of literals."""
    path = root / RECORDS_FILE
    src = load(root, path) if path.is_file() else None
    span = table_span(src) if src else None
    if not span:
        return []
    pairs = [(o, c) for o, c in src.literals if span[0] <= o < span[1]]
    records = []
    for (offset, name), (next_offset, file) in zip(pairs, pairs[1:]):
        between = src.code[offset + len(name) + 2:next_offset].strip()
        if between == "," and re.fullmatch(r"\w+", name) and re.fullmatch(r"\w+/\w+", file):
            records.append(Record(name, file, src.line(offset)))
    return records


def constants_of(src):
    """{name: (line, literals)} of the file's string constants initialised with literals."""
    constants = {}
    for m in CONSTANT.finditer(src.code):
        if '"' in m.group(2):
            constants[m.group(1)] = (src.line(m.start()), src.literals_in(m.start(2), m.end(2)))
    return constants


def literal_returners(sources):
    """{function: [(file:line, literal)]} of the functions whose body is `return "...";`."""
    returners = collections.defaultdict(list)
    for src in sources:
        for m in RETURNS_LITERAL.finditer(src.code):
            if m.group(1) not in KEYWORDS:
                literal = src.literals_in(m.start(2), m.end(2))[0]
                returners[m.group(1)].append((f"{src.rel}:{src.line(m.start(2))}", literal))
    return returners


def literal_behind(src, start, end, constants, returners):
    """Where the name argument code[start:end] of a FindByName call gets a literal, or ''."""
    if '"' in src.code[start:end]:
        return "(the literal " + ", ".join(f'"{c}"' for c in src.literals_in(start, end)) + ")"
    why = []
    for m in re.finditer(r"\b([A-Za-z_]\w*)\b(\s*\()?", src.code[start:end]):
        if m.group(1) in constants and not m.group(2):
            line, literals = constants[m.group(1)]
            why.append(f"{m.group(1)} = " + " / ".join(f'"{c}"' for c in literals) + f" (line {line})")
        elif m.group(1) in returners and m.group(2):
            why += [f'{m.group(1)}() returns "{c}" ({where})' for where, c in returners[m.group(1)]]
    return ("where " + "; ".join(why)) if why else ""


def find_by_name_calls(src, returners):
    """(a): FindByName( calls whose name argument is a literal, directly or not."""
    found, constants = [], constants_of(src)
    for m in re.finditer(r"\bFindByName\s*\(", src.code):
        close = matching(src.code, m.end() - 1)
        arguments = src.code[m.end():close]
        comma = arguments.rfind(",")  # the name is the last argument
        start = m.end() + comma + 1
        why = literal_behind(src, start, close, constants, returners)
        if why:
            call = " ".join(src.text[m.start():close + 1].split())
            found.append(Violation("module names", src.rel, src.line(m.start()),
              f"module looked up by a literal name: {call} {why}"))
    return found


def name_comparisons(src):
    """(b): a module's Name compared with a literal."""
    found = []
    for m in COMPARISON.finditer(src.code):
        line = src.line(m.start())
        found.append(Violation("module names", src.rel, line,
          f"module Name compared with a literal: {src.lines[line - 1].strip()}"))
    return found


def allowed_literal(src, line, literal):
    return any(src.rel == path and literal == name and context in src.lines[line - 1]
      for path, name, context, _ in NAME_LITERAL_ALLOWLIST)


def name_literals(src, names, reported):
    """(c): literals whose whole content is a module Name, outside the table."""
    found, span = [], table_span(src)
    for offset, literal in src.literals:
        line = src.line(offset)
        if literal not in names or (src.rel, line) in reported or allowed_literal(src, line, literal):
            continue
        if span and span[0] <= offset < span[1]:
            continue
        found.append(Violation("module names", src.rel, line,
          f'module name "{literal}" as a string literal outside the records\' table: '
          f"{src.lines[line - 1].strip()}"))
    return found


def check_module_names(root, records):
    names = {r.name for r in records}
    sources = list(cxx_sources(root, NAME_FOLDERS))
    returners = literal_returners(sources)
    found = []
    for src in sources:
        lookups = find_by_name_calls(src, returners) + name_comparisons(src)
        reported = {(v.path, v.line) for v in lookups}
        found += lookups + name_literals(src, names, reported)
    return found


# ---------------------------------------------------------------- 5. includes

INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*([<"])([^>"\n]+)[>"]', re.M)


def header_index(root):
    """{file name: [paths]} of the project's C++ files."""
    index = collections.defaultdict(list)
    for src in cxx_sources(root, HEADER_FOLDERS):
        index[src.rel.rsplit("/", 1)[-1]].append(src.rel)
    return index


def resolve(index, includer, name):
    """The project file an #include "name" means, or None: one of the includer's folder
    first, then one of the product (vtkModules/, libraries/, plugin/)."""
    candidates = [p for p in index.get(name.rsplit("/", 1)[-1], []) if ("/" + p).endswith("/" + name)]
    folder = includer.rsplit("/", 1)[0] + "/"
    product = tuple(f + "/" for f in CYCLE_FOLDERS)
    candidates.sort(key=lambda p: (not p.startswith(folder), not p.startswith(product), p))
    return candidates[0] if candidates else None


def includes_of(src, index):
    """(line, included name, project file or None) of each #include of a file."""
    for m in INCLUDE.finditer(src.text):
        if src.code[m.start():m.end()].strip().startswith("#"):  # not in a comment
            name = m.group(2).strip()
            local = m.group(1) == '"' and not name.endswith("Module.h")
            yield src.line(m.start()), name, resolve(index, src.rel, name) if local else None


def node_of(rel):
    """A class's node: its file without the suffix (its .h and .cxx are one)."""
    for suffix in sorted(CXX_SUFFIXES, key=len, reverse=True):
        if rel.endswith(suffix):
            return rel[:-len(suffix)]
    return rel


def layering_problem(includer, name, target):
    """What is wrong with includer including name (found as target), or ''."""
    base = name.rsplit("/", 1)[-1]
    target = target or ""
    if includer.startswith(("libraries/Core/", "libraries/Images/")):
        if target.startswith("vtkModules/"):
            return "a vtkModules header"
        if base.startswith("vtk") and base.endswith(".h"):
            return "a VTK header"
    if includer.startswith("vtkModules/") and target.startswith("libraries/Toolkit/"):
        return "a libraries/Toolkit header"
    if includer.startswith(("libraries/", "vtkModules/")):
        for folder in ("testing/", "bench/", "plugin/"):
            if target.startswith(folder):
                return f"a {folder} header"
    return ""


def include_graph(root, index):
    """({node: {node: (file, line, name)}}, layering violations)."""
    edges, found = collections.defaultdict(dict), []
    for src in cxx_sources(root, CYCLE_FOLDERS):
        for line, name, target in includes_of(src, index):
            problem = layering_problem(src.rel, name, target)
            if problem:
                layer = "/".join(src.rel.split("/")[:2 if src.rel.startswith("libraries/") else 1])
                found.append(Violation("includes", src.rel, line,
                  f"layering: {layer} includes {problem} ({name})"))
            if target and target.startswith(tuple(f + "/" for f in CYCLE_FOLDERS)):
                source, goal = node_of(src.rel), node_of(target)
                if source != goal and goal not in edges[source]:
                    edges[source][goal] = (src.rel, line, name)
    return edges, found


def strongly_connected(edges):
    """The components of the graph with more than one node (Tarjan)."""
    index, low, stack, on_stack, components = {}, {}, [], set(), []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for goal in sorted(edges.get(node, {})):
            if goal not in index:
                visit(goal)
                low[node] = min(low[node], low[goal])
            elif goal in on_stack:
                low[node] = min(low[node], index[goal])
        if low[node] == index[node]:
            component = set()
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.add(member)
                if member == node:
                    break
            if len(component) > 1:
                components.append(component)

    for node in sorted(edges):
        if node not in index:
            visit(node)
    return components


def elementary_cycles(component, edges, limit=200):
    """Every cycle of a component once, from its smallest node (at most `limit`)."""
    cycles = []
    order = sorted(component)
    for k, start in enumerate(order):
        allowed = set(order[k:])
        paths = [[start]]
        while paths and len(cycles) < limit:
            path = paths.pop()
            for goal in sorted(edges.get(path[-1], {}), reverse=True):
                if goal == start:
                    cycles.append(path)
                elif goal in allowed and goal not in path:
                    paths.append(path + [goal])
    return cycles


def cycle_violation(cycle, edges):
    steps = [edges[a][b] for a, b in zip(cycle, cycle[1:] + cycle[:1])]
    names = " -> ".join(pathlib.PurePath(n).name for n in cycle + cycle[:1])
    how = "; ".join(f"{f.rsplit('/', 1)[-1]}:{line} includes {name}" for f, line, name in steps)
    first = steps[0]
    return Violation("includes", first[0], first[1],
      f"include cycle through {len(cycle)} classes (limit: no cycle): {names} ({how})")


def check_includes(root):
    edges, found = include_graph(root, header_index(root))
    for component in strongly_connected(edges):
        found += [cycle_violation(c, edges) for c in elementary_cycles(component, edges)]
    return found


# ---------------------------------------------------------------- 6. shader folders


def check_record_files(root, records):
    """Each record's File: in a slot folder, present, and nobody else's."""
    found, seen = [], collections.Counter()
    for r in records:
        folder = r.file.split("/")[0]
        seen[r.file] += 1
        if folder not in SLOT_FOLDERS:  # parts/ and passes/ included
            found.append(Violation("shader folders", RECORDS_FILE, r.line,
              f'record "{r.name}": File {r.file} is not in a slot folder (shaders/{folder}/)'))
        if not (root / "shaders" / (r.file + ".glsl")).is_file():
            found.append(Violation("shader folders", RECORDS_FILE, r.line,
              f'record "{r.name}": File shaders/{r.file}.glsl does not exist'))
        if seen[r.file] == 2:
            found.append(Violation("shader folders", RECORDS_FILE, r.line,
              f"shaders/{r.file}.glsl is the File of several records (limit 1)"))
    return found


def check_shader_folders(root, records):
    shaders = root / "shaders"
    found = check_record_files(root, records)
    files = {r.file for r in records}
    for folder in SLOT_FOLDERS:
        for glsl in sorted((shaders / folder).rglob("*.glsl")):
            if glsl.relative_to(shaders).with_suffix("").as_posix() not in files:
                found.append(Violation("shader folders", glsl.relative_to(root).as_posix(), 1,
                  "a slot folder's file with no record in BuiltInModules() (0 records, needs 1)"))
    folders = sorted(p for p in shaders.iterdir() if p.is_dir()) if shaders.is_dir() else []
    for folder in folders:
        if folder.name not in SLOT_FOLDERS + NON_MODULE_FOLDERS:
            found.append(Violation("shader folders", folder.relative_to(root).as_posix(), 1,
              "a shaders/ folder that is neither a slot's nor parts/ nor passes/"))
    return found


# ---------------------------------------------------------------- running


def run_checks(root):
    """Every violation under root, check by check."""
    SOURCES.clear()
    records = parse_records(root)
    found = []
    if not records:
        found.append(Violation("module names", RECORDS_FILE, 1,
          "no records found in BuiltInModules() (0 records): checks 4 and 6 cannot run"))
    found += check_file_lengths(root)
    found += check_data_members(root)
    found += check_function_lengths(root)
    found += check_module_names(root, records)
    found += check_includes(root)
    found += check_shader_folders(root, records)
    return found


def report(found):
    found = sorted(found, key=lambda v: (CHECKS.index(v.check), v.path, v.line))
    for v in found:
        print(f"{v.path}:{v.line}: {v.message}")
    counts = collections.Counter(v.check for v in found)
    if not found:
        print(f"check-architecture: clean ({', '.join(CHECKS)} all within limits)")
        return 0
    print(f"check-architecture: {len(found)} violation(s): " +
      ", ".join(f"{counts[c]} {c}" for c in CHECKS if counts[c]))
    return 1


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        print("\n".join(__doc__.strip().splitlines()[-2:]))
        return 2
    default = pathlib.Path(__file__).resolve().parent.parent
    root = pathlib.Path(argv[1]).resolve() if len(argv) == 2 else default
    return report(run_checks(root))


# ---------------------------------------------------------------- self-test

WIDE_CLASS = """class Wide{number} : public Base
{{
public:
  static Wide{number}* New();
  vtkTypeMacro(Wide{number}, Base);
  using Index = int;
  typedef double Real;
  enum Mode {{ FIRST, SECOND, THIRD }};
  struct Inner {{ int X; int Y; }};
  friend class Other;
  static constexpr int Limit = 3;
  void Run(int a = 1, int b = 2);
  int Get() const {{ return this->M0; }}
  bool operator==(const Wide{number}&) const;

protected:
{members}
  double Box[3] = {{ 1, 2, 3 }};
  std::function<void(int, int)> Callback;
  void (*Hook)(int) = nullptr;
  int Left = 0, Right = 1;

private:
  Wide{number}(const Wide{number}&) = delete;
}};
"""


def function_text(name, body_lines):
    body = "".join(f"  total += {k};\n" for k in range(body_lines - 1))
    return f"int {name}()\n{{\n  int total = 0;\n{body}}}\n"


def self_test_files():
    """{path: text} of a tiny tree with one violation of each kind (and near misses)."""
    table = ('std::deque<vtkRaystageModule> BuiltInModules()\n{\n  std::deque<vtkRaystageModule> all = {\n'
      '    Module(Slot::Output, 0, "Final", "output/final"),\n'
      '    Module(Slot::Output, -1, "Partial", "output/partial"),\n  };\n  return all;\n}\n')
    lookup = ('#include "vtkRaystageModules.h"\n// A comment may say "Partial".\n'
      'const char* const FinalOutput = "Final";\n'
      'void Use()\n{\n  auto* m = vtkRaystageModules::FindByName(Slot::Output, "Partial");\n'
      '  auto* f = vtkRaystageModules::FindByName(Slot::Output, FinalOutput);\n'
      '  bool partial = m->Name == "Partial";\n'
      '  Report("the DVR result is Partial");\n}\n')
    return {
      RECORDS_FILE: table,
      "shaders/output/final.glsl": "vec4 rs_output() { return vec4(1.0); }\n",
      "shaders/output/partial.glsl": "vec4 rs_output() { return vec4(0.5); }\n",
      "shaders/output/orphan.glsl": "vec4 rs_output() { return vec4(0.0); }\n",
      "shaders/parts/trace.glsl": "// an included part\n",
      "vtkModules/Long/Long.cxx": "// filler\n" * (FILE_LINES + 1),
      "vtkModules/Long/Fine.cxx": "// filler\n" * FILE_LINES,
      "libraries/Core/Wide.h": WIDE_CLASS.format(number=31,
        members="".join(f"  int M{k} = 0;\n" for k in range(26))),
      "libraries/Core/Narrow.h": WIDE_CLASS.format(number=30,
        members="".join(f"  int M{k} = 0;\n" for k in range(25))),
      "testing/cxx/Functions.cxx": function_text("TooLong", FUNCTION_LINES + 1) + "\n"
        + function_text("LongEnough", FUNCTION_LINES),
      "vtkModules/Rendering/Lookup.cxx": lookup,
      "vtkModules/Cycle/First.h": '#include "Second.h"\n',
      "vtkModules/Cycle/Second.h": "class Second;\n",
      "vtkModules/Cycle/Second.cxx": '#include "Second.h"\n#include "First.h"\n',
      "libraries/Core/Layered.cxx": '#include "vtkObject.h"\n',
    }


# (what, check, file, text in the message, expected): each must be (or not be) reported.
SELF_TEST_EXPECTATIONS = (
  ("801-line .cxx", "file length", "vtkModules/Long/Long.cxx", "801 lines", True),
  ("800-line .cxx", "file length", "vtkModules/Long/Fine.cxx", "", False),
  ("class with 31 members", "data members", "libraries/Core/Wide.h", "Wide31: 31 data", True),
  ("class with 30 members", "data members", "libraries/Core/Narrow.h", "", False),
  ("61-line function", "function length", "testing/cxx/Functions.cxx", "61 lines", True),
  ("60-line function", "function length", "testing/cxx/Functions.cxx", "LongEnough", False),
  ("FindByName with a literal", "module names", "vtkModules/Rendering/Lookup.cxx",
    'FindByName(Slot::Output, "Partial")', True),
  ("FindByName through a constant", "module names", "vtkModules/Rendering/Lookup.cxx",
    'FinalOutput = "Final" (line 3)', True),
  ("Name compared with a literal", "module names", "vtkModules/Rendering/Lookup.cxx",
    'compared with a literal: bool partial = m->Name == "Partial";', True),
  ("module name as a bare literal", "module names", "vtkModules/Rendering/Lookup.cxx",
    'module name "Final" as a string literal', True),
  ("module name in a longer message", "module names", "vtkModules/Rendering/Lookup.cxx",
    "DVR result", False),
  ("module name in a comment", "module names", "vtkModules/Rendering/Lookup.cxx", "comment", False),
  ("two-file include cycle", "includes", "vtkModules/Cycle/First.h",
    "cycle through 2 classes (limit: no cycle): First -> Second -> First", True),
  ("VTK header in libraries/Core", "includes", "libraries/Core/Layered.cxx", "a VTK header", True),
  ("slot file with no record", "shader folders", "shaders/output/orphan.glsl", "no record", True),
  ("slot file with its record", "shader folders", "shaders/output/partial.glsl", "", False),
)


def self_test():
    with tempfile.TemporaryDirectory(prefix="raystage-architecture-") as folder:
        root = pathlib.Path(folder)
        for rel, text in self_test_files().items():
            (root / rel).parent.mkdir(parents=True, exist_ok=True)
            (root / rel).write_text(text)
        found = run_checks(root)
    report(found)
    failures = 0
    for what, check, path, text, expected in SELF_TEST_EXPECTATIONS:
        hit = any(v.check == check and v.path == path and text in v.message for v in found)
        failures += hit != expected
        verdict = "ok" if hit == expected else "FAILED"
        print(f"self-test {verdict}: {what} {'reported' if hit else 'not reported'} ({check})")
    print(f"check-architecture --self-test: {len(SELF_TEST_EXPECTATIONS) - failures} of "
      f"{len(SELF_TEST_EXPECTATIONS)} expectations met")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
