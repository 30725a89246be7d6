#include "man_page.h"

#include <sstream>

namespace arap::app {
namespace {

// The page's fixed text, roff already. The commands' and options' sections come from the CLI between them.
constexpr const char* kDescription = R"(.SH DESCRIPTION
.B arap
deforms a triangle mesh as rigidly as possible (Sorkine and Alexa 2007, "As-Rigid-As-Possible Surface Modeling"):
some vertices are pinned (\fIstable\fR), some are moved (\fIhandles\fR, translated and rotated), and every other
vertex follows so that each cell of the surface turns and moves as a rigid body as nearly as it can.
The solver alternates a local step (the best rotation of each cell, from the SVD of its covariance, reflections
excluded) and a global step (a sparse linear system in the free vertices, whose matrix, the cotangent Laplacian, is
factored once per constraint set), accelerated by L\-BFGS by default, until the shape has settled within a tolerance
of the bounding box's diagonal.
.PP
Meshes are read from OFF, OBJ, PLY (ASCII or binary) and STL; polygons are split into triangles for the solver.
The deformed mesh is written to the input's own format as the input file with its vertices moved: the same faces in
the same order, texture coordinates, colours, groups and materials as they were, stored normals turned by the
rotation of their vertex.
Written to another format, it keeps what that format can hold and says in a warning what it drops.
Every file is written to a temporary file and renamed, and the input is never replaced unless
.B \-\-force
is given.
)";

constexpr const char* kScenes = R"(.SH SCENE FILES
A scene (JSON) holds a deformation: the mesh, its constraints and solver settings.
.PP
.RS
.nf
{ "mesh": "bar.off",
  "fixed": [0, 1, 2],
  "handles": [ { "vertices": [330, 331, 332], "translate": [75, \-90, 0],
                 "rotate": { "axis": [0, 0, 1], "degrees": 30,
                             "center": [15, 150, \-15] } } ],
  "solver": { "max_iterations": 100, "tolerance": 1e\-4 } }
.fi
.RE
.PP
\fB"mesh"\fR is relative to the scene file. Each handle group moves rigidly: rotated about \fB"center"\fR (by
default the centroid of its start positions), then translated; it starts from its vertices' rest positions, or from
\fB"start_positions"\fR (one [x, y, z] per vertex). Fixed vertices stay at their rest positions, or at
\fB"fixed_positions"\fR. \fB"region"\fR (ids, or {"group": k} of a selection) limits what may move: outside it
nothing moves, bit for bit, and the solve costs what the region costs. \fB"selection"\fR names a libigl .dmat file
whose groups handles take as {"group": k, ...}; groups no handle names are pinned. \fB"baked"\fR lists earlier
edits, each solved and made the rest pose before the next. \fB"solver"\fR takes the settings of
.BR "arap deform" ,
with _ for \-; options given on the command line override them. An unknown key is an error naming it.
.PP
Wherever a scene lists vertex ids (\fB"fixed"\fR, a handle's \fB"vertices"\fR, \fB"region"\fR, also inside
\fB"baked"\fR), a selector may choose them on the rest mesh instead: {"box": {"min": [x, y, z], "max": [x, y, z]}},
{"sphere": {"center": [x, y, z], "radius": r}}, {"plane": {"point": [x, y, z], "normal": [x, y, z]}},
{"lowest": f, "axis": "y"}, {"highest": f}, {"rings": k, "around": [x, y, z]} or {"file": "ids.txt"} (a .txt of
ids or a one-column .dmat beside the scene). An array of selectors is their union; \fB"units": "fraction"\fR gives
points as fractions of the bounding box and radii as fractions of its diagonal.
.B arap deform
prints what each selector chose; one that chooses no vertex is an error naming its key.
.PP
Deformation-survey constraints (Botsch and Sorkine 2008) are the other input of
.BR "arap deform" :
a .sel file with one status per vertex (0 fixed, 1 free, 2 handle) and a .def file with a 4 by 4 row-major matrix
M, each handle vertex p going to M [p; 1].
)";

constexpr const char* kTail = R"(.SH EXIT STATUS
.TP
.B 0
Done.
.B arap deform
running out of iterations is a result, reported with a warning and as "converged": false.
.TP
.B 1
Usage error.
.TP
.B 2
Bad input or output: a mesh, scene, selection or transform that cannot be read, or an output that cannot be
written. The message is one sentence naming the file, and the line or the id where there is one.
.TP
.B 3
Numerical failure (a factorization that is not positive definite, a step that is not finite).
.TP
.B 4
.B arap view
cannot run here: no display, no OpenGL 3.3 core context, or shaders that do not build.
.SH ENVIRONMENT
.TP
.B OMP_NUM_THREADS
The most threads the solver uses (default: one per core). Each iteration runs on as many of them as the last
iterations found fastest, so a busy core costs little.
.TP
.B OPENBLAS_NUM_THREADS
Threads of each BLAS call of the factorization (default: one: the factorization's own threads call it at once,
and spinning BLAS threads take cores).
.TP
.B ARAP_SHADER_DIR
A folder of GLSL files that
.B arap view
reads instead of its embedded shaders, and reloads on F5.
.TP
.B DISPLAY
The X display of
.BR "arap view" ;
under Xvfb, LIBGL_ALWAYS_SOFTWARE=1 gives Mesa's software renderer.
.TP
.B XDG_CONFIG_HOME
Where the viewer keeps its list of recent meshes (arap/recent_meshes.txt; default ~/.config).
.SH FILES
.TP
.I <mesh stem>_deformed.<ext>
Where
.B arap view
saves the deformed mesh (Ctrl+S) unless
.B \-o
says otherwise, beside the mesh.
.TP
.I <mesh stem>_scene.json
Where it saves the session as a scene (Ctrl+Shift+S).
.TP
.I arap_screenshot_NNN.png
Its screenshots (P), in the current directory.
.SH EXAMPLES
Bend a bar as a scene says, and write a report of the solve:
.PP
.RS
.nf
arap deform bar.off \-\-scene bar.json \-o bar_bent.off \-\-report report.json
.fi
.RE
.PP
The deformation survey's bar, twisted by its .def file, with the paper's plain iteration:
.PP
.RS
.nf
arap deform survey_bar.off \-\-sel survey_bar.sel \-\-def survey_bar.def \e
    \-o twisted.obj \-\-acceleration none \-\-energy spokes
.fi
.RE
.PP
Pin and drag a mesh by hand, starting from a scene:
.PP
.RS
.nf
arap view bar.off \-\-scene bar.json
.fi
.RE
.SH SEE ALSO
The documents in docs/ of the source tree: cli.md, scene-format.md, viewer.md, file-formats.md, algorithm.md,
python.md, installing.md and performance.md; the Python module
.BR arap ,
and the C++ package arap::arap (find_package(arap CONFIG)).
.PP
O. Sorkine and M. Alexa, As-Rigid-As-Possible Surface Modeling, Symposium on Geometry Processing 2007.
)";

// The option's names as the page shows them: "\fB\-o\fR, \fB\-\-output\fR \fITEXT\fR".
std::string optionTerm(const CLI::Option& option) {
  std::string term;
  std::istringstream names(option.get_name(false, true));
  for (std::string name; std::getline(names, name, ',');) {
    if (!term.empty()) term += ", ";
    term += "\\fB" + roffEscape(name) + "\\fR";
  }
  const std::string type = option.get_type_name();
  if (!type.empty() && option.get_type_size() != 0) term += " \\fI" + roffEscape(type) + "\\fR";
  return term;
}

void writeCommand(std::ostream& out, const CLI::App& command) {
  out << ".SS " << roffEscape(command.get_name()) << "\n";
  out << roffEscape(command.get_description()) << "\n";
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_group().empty()) continue;  // Hidden.
    out << ".TP\n";
    if (option->get_positional()) {
      out << "\\fI" << roffEscape(option->get_name()) << "\\fR\n";
    } else {
      out << optionTerm(*option) << "\n";
    }
    std::string text = option->get_description();
    if (!option->get_default_str().empty()) text += " Default: " + option->get_default_str() + ".";
    if (option->get_required() && !option->get_positional()) text += " Required.";
    out << roffEscape(text) << "\n";
  }
}

}  // namespace

std::string roffEscape(const std::string& text) {
  std::string out;
  bool lineStart = true;
  for (const char c : text) {
    if (lineStart && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-') {
      out += "\\-";
    } else {
      out += c;
    }
    lineStart = c == '\n';
  }
  return out;
}

std::string manPage(const CLI::App& app, const std::vector<ManTable>& tables, const std::string& version) {
  std::ostringstream out;
  out << ".TH ARAP 1 \"\" \"arap " << roffEscape(version) << "\" \"User Commands\"\n";
  out << ".SH NAME\narap \\- As\\-Rigid\\-As\\-Possible deformation of triangle meshes, in batch or by hand\n";
  out << ".SH SYNOPSIS\n";
  for (const CLI::App* command : app.get_subcommands({})) {
    out << ".B arap " << roffEscape(command->get_name()) << "\n[\\fIOPTIONS\\fR]";
    for (const CLI::Option* option : command->get_options()) {
      if (!option->get_positional()) continue;
      const std::string name = "\\fI" + roffEscape(option->get_name()) + "\\fR";
      out << " " << (option->get_required() ? name : "[" + name + "]");
    }
    out << "\n.br\n";
  }
  out << ".B arap \\-\\-version\n";
  out << kDescription;
  out << ".SH COMMANDS\n";
  for (const CLI::App* command : app.get_subcommands({})) writeCommand(out, *command);
  for (const ManTable& table : tables) {
    out << ".SH " << roffEscape(table.title) << "\n";
    for (const auto& [term, text] : table.rows)
      out << ".TP\n.B " << roffEscape(term) << "\n" << roffEscape(text) << "\n";
  }
  out << kScenes << kTail;
  return out.str();
}

}  // namespace arap::app
