// aglib: the functions of thesis appendix 10.3 under their names, argument orders and defaults,
// each a few lines calling AgWorld (docs/aglib.md). The arguments are taken apart here rather
// than by pybind11's casters, so that a wrong one is refused with the function's and the
// argument's names (pybind11 names only the function and lists its signatures).
#include "aglib.h"  // first: pybind11 before the standard containers (pybind.h)

#include <algorithm>
#include <array>
#include <climits>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/resourcefolder.h"

namespace py = pybind11;

namespace somod::python {
namespace {

using runtime::AgError;

// A signature such as "vh px pz | ox oz" (those after '|' may be left out), taken apart once when
// the function is defined rather than at every call (scripts call vhwalking for every actor
// every frame).
struct Signature {
    std::vector<std::string> names;
    std::size_t required = 0;

    explicit Signature(std::string_view signature)
    {
        required = std::string_view::npos;
        std::size_t start = 0;
        while (start < signature.size()) {
            const auto end = std::min(signature.find(' ', start), signature.size());
            const auto word = signature.substr(start, end - start);
            if (word == "|")
                required = names.size();
            else if (!word.empty())
                names.emplace_back(word);
            start = end + 1;
        }
        if (required == std::string_view::npos)
            required = names.size();
    }
};

// The arguments of one call, against its function's signature. Values are borrowed from the
// call's args and kwargs.
class Arguments {
public:
    static constexpr std::size_t maxArguments = 12;  // setcamera has 9

    Arguments(std::string_view function, const Signature& signature, const py::args& args, const py::kwargs& kwargs)
        : function_(function), names_(signature.names), required_(signature.required)
    {
        if (args.size() > names_.size())
            refuse(AgError::Kind::Type, "takes at most " + std::to_string(names_.size()) + " arguments (" +
                                            std::to_string(args.size()) + " given): " + usage());
        for (std::size_t i = 0; i < args.size(); ++i)
            values_[i] = args[i].ptr();
        for (const auto& [key, value] : kwargs) {
            const auto name = py::str(key).cast<std::string>();
            const auto at = std::find(names_.begin(), names_.end(), name);
            if (at == names_.end())
                refuse(AgError::Kind::Type, "has no argument '" + name + "': " + usage());
            auto& slot = values_[static_cast<std::size_t>(at - names_.begin())];
            if (slot)
                refuse(AgError::Kind::Type, "argument '" + name + "' is given twice");
            slot = value.ptr();
        }
        for (std::size_t i = 0; i < required_; ++i)
            if (!values_[i])
                refuse(AgError::Kind::Type, "argument '" + names_[i] + "' is missing: " + usage());
    }

    // An optional argument given as None is left out; a required one must be of its type.
    bool given(std::size_t i) const
    {
        return values_[i] != nullptr && (values_[i] != Py_None || i < required_);
    }

    double number(std::size_t i, double fallback = 0) const
    {
        if (!given(i))
            return fallback;
        PyObject* value = values_[i];
        if (!PyFloat_Check(value) && !PyLong_Check(value))
            wrongType(i, "a number");
        const double d = PyFloat_AsDouble(value);
        if (d == -1.0 && PyErr_Occurred()) {  // an int too large for a double
            PyErr_Clear();
            refuse(AgError::Kind::Value, names_[i] + " is too large");
        }
        return d;
    }

    // An integer within int's range.
    int integer(std::size_t i, int fallback = -1) const
    {
        const auto value = wide(i, fallback);
        if (value < INT_MIN || value > INT_MAX)
            refuse(AgError::Kind::Value, names_[i] + " " + std::to_string(value) + " is out of range");
        return static_cast<int>(value);
    }

    // A virtual object's id: one out of int's range exists no more than any other unknown id.
    int id(std::size_t i, int fallback = -1) const
    {
        const auto value = wide(i, fallback, "does not exist");
        if (value < INT_MIN || value > INT_MAX)
            refuse(AgError::Kind::Value, names_[i] + " " + std::to_string(value) + " does not exist");
        return static_cast<int>(value);
    }

    std::int64_t wide(std::size_t i, std::int64_t fallback, const char* tooLarge = "is out of range") const
    {
        if (!given(i))
            return fallback;
        PyObject* value = values_[i];
        if (!PyLong_Check(value) || PyBool_Check(value))
            wrongType(i, "an integer");
        int overflow = 0;
        const long long n = PyLong_AsLongLongAndOverflow(value, &overflow);
        if (overflow != 0)
            refuse(AgError::Kind::Value, names_[i] + " " + py::repr(value).cast<std::string>() + " " + tooLarge);
        return n;
    }

    bool flag(std::size_t i, bool fallback = false) const
    {
        if (!given(i))
            return fallback;
        if (!PyLong_Check(values_[i]))
            wrongType(i, "0 or 1 (or False or True)");
        return PyObject_IsTrue(values_[i]) == 1;
    }

    std::string text(std::size_t i, std::string fallback = {}) const
    {
        if (!given(i))
            return fallback;
        if (!PyUnicode_Check(values_[i]))
            wrongType(i, "a string");
        return utf8(i, values_[i]);
    }

    // A file name: a string or an os.PathLike.
    std::string file(std::size_t i) const
    {
        PyObject* value = values_[i];
        if (PyUnicode_Check(value))
            return utf8(i, value);
        py::object path = py::reinterpret_steal<py::object>(PyOS_FSPath(value));
        if (!path || !PyUnicode_Check(path.ptr())) {
            PyErr_Clear();
            wrongType(i, "a file name (a string)");
        }
        return utf8(i, path.ptr());
    }

    // A joint (or a part) by index or by name; none when left out or negative.
    runtime::AgJoint joint(std::size_t i) const
    {
        if (!given(i))
            return {};
        if (PyUnicode_Check(values_[i]))
            return {-1, utf8(i, values_[i])};
        if (!PyLong_Check(values_[i]) || PyBool_Check(values_[i]))
            wrongType(i, "a joint's index or name");
        return {integer(i), {}};
    }

private:
    [[noreturn]] void refuse(AgError::Kind kind, const std::string& message) const
    {
        throw AgError(kind, std::string(function_) + ": " + message);
    }

    [[noreturn]] void wrongType(std::size_t i, const char* wanted) const
    {
        refuse(AgError::Kind::Type,
               "argument '" + names_[i] + "' must be " + wanted + ", not " + Py_TYPE(values_[i])->tp_name);
    }

    std::string utf8(std::size_t i, PyObject* value) const
    {
        Py_ssize_t size = 0;
        const char* bytes = PyUnicode_AsUTF8AndSize(value, &size);
        if (!bytes) {
            PyErr_Clear();
            refuse(AgError::Kind::Value, "argument '" + names_[i] + "' is not text that UTF-8 can hold");
        }
        std::string text(bytes, static_cast<std::size_t>(size));
        if (text.find('\0') != std::string::npos)
            refuse(AgError::Kind::Value, "argument '" + names_[i] + "' holds a NUL character");
        return text;
    }

    // "vhwalk(vh, px, pz, [ox, oz])", as appendix 10.3 writes it.
    std::string usage() const
    {
        std::string text = std::string(function_) + "(";
        for (std::size_t i = 0; i < names_.size(); ++i)
            text += std::string(i == 0 ? "" : ", ") + (i == required_ ? "[" : "") + names_[i];
        return text + (required_ < names_.size() ? "])" : ")");
    }

    std::string_view function_;
    const std::vector<std::string>& names_;
    std::size_t required_;
    std::array<PyObject*, maxArguments> values_{};  // null: not given
};

std::optional<runtime::AgWorldOptions> configured;
std::unique_ptr<runtime::AgWorld> current;
std::filesystem::path defaultResources;

// Without a program that set the world up: plain python3 running a script (or none).
runtime::AgWorldOptions optionsFromSys()
{
    runtime::AgWorldOptions options;
    std::error_code error;
    options.scriptFolder = std::filesystem::current_path(error);
    const auto sys = py::module_::import("sys");
    if (py::hasattr(sys, "argv")) {
        const auto argv = sys.attr("argv").cast<py::list>();
        for (std::size_t i = 1; i < argv.size(); ++i)
            options.args.push_back(py::str(argv[i]).cast<std::string>());
        if (!argv.empty()) {
            const std::filesystem::path script = py::str(argv[0]).cast<std::string>();
            if (!script.empty() && std::filesystem::is_regular_file(script, error))
                options.scriptFolder = std::filesystem::absolute(script, error).parent_path();
        }
    }
    return options;
}

// A long update or sowait stops for Ctrl-C.
void pollSignals()
{
    if (PyErr_CheckSignals() != 0)
        throw py::error_already_set();
}

// A matrix as a list of four rows, the translation in the last (Open Inventor's convention,
// that of the .so files).
py::list rows(const runtime::Affine& matrix)
{
    py::list result;
    for (int r = 0; r < 4; ++r) {
        py::list row;
        for (int c = 0; c < 4; ++c)
            row.append(matrix(c, r));
        result.append(row);
    }
    return result;
}

// Defines `name` on the module: its arguments are taken apart against `signature`.
template <typename Body>
void define(py::module_& module, const char* name, const char* signature, const char* doc, Body body)
{
    auto parsed = std::make_shared<const Signature>(signature);
    if (parsed->names.size() > Arguments::maxArguments)
        throw std::logic_error(std::string(name) + ": more arguments than Arguments holds");
    module.def(
        name,
        [name, parsed, body](const py::args& args, const py::kwargs& kwargs) -> py::object {
            const Arguments a(name, *parsed, args, kwargs);
            return body(a);
        },
        doc);
}

}  // namespace

runtime::AgWorld& world()
{
    if (!current) {
        auto options = configured ? *configured : optionsFromSys();
        if (options.resources.empty())
            options.resources = defaultResources;
        if (!options.poll)
            options.poll = pollSignals;
        current = std::make_unique<runtime::AgWorld>(std::move(options));
    }
    return *current;
}

runtime::AgWorld* existingWorld()
{
    return current.get();
}

void configureWorld(runtime::AgWorldOptions options)
{
    configured = std::move(options);
    current.reset();
}

void adoptWorld(std::unique_ptr<runtime::AgWorld> world)
{
    current = std::move(world);
}

void releaseWorld()
{
    current.reset();
}

void setDefaultResources(std::filesystem::path folder)
{
    defaultResources = std::move(folder);
}

void defineAglib(py::module_& m)
{
    py::options options;
    options.disable_function_signatures();  // every function takes (*args, **kwargs); the docs say more
    m.doc() = "ACE's Python interface (Kallmann's thesis, appendix 10.3) over somod's runtime: actors and "
              "smart objects in one id space, millimetres, angles in degrees. See docs/aglib.md.";
    py::register_local_exception_translator([](std::exception_ptr thrown) {
        try {
            if (thrown)
                std::rethrow_exception(thrown);
        } catch (const AgError& error) {
            PyObject* type = error.kind() == AgError::Kind::Type    ? PyExc_TypeError
                             : error.kind() == AgError::Kind::Value ? PyExc_ValueError
                                                                    : PyExc_RuntimeError;
            PyErr_SetString(type, error.what());
        }
    });
    const auto none = [] { return py::object(py::none()); };
    using A = const Arguments&;
    // What a PythonFunc's time budget raises (pythonfunc.cpp): not an Exception, so that
    // `except Exception` lets it through.
    m.attr("PythonFuncTimeout") = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
        "aglib.PythonFuncTimeout", "Raised into a PythonFunc that runs over its time budget.", PyExc_BaseException,
        nullptr));

    // The simulation.
    define(m, "cmdline", "", "s = cmdline(): the arguments after the script's name, joined by spaces.",
           [](A) { return py::object(py::str(world().commandLine())); });
    define(m, "update", "| n", "update([n]): plays n frames (default 1) at the fixed step (25 a second).",
           [none](A a) { world().update(a.wide(0, 1)); return none(); });
    define(m, "lastframe", "", "f = lastframe(): the number of frames played so far.",
           [](A) { return py::object(py::int_(world().lastFrame())); });
    define(m, "setcury", "y", "setcury(y): the height (mm) new actors and objects, walks and vosetpos take.",
           [none](A a) { world().setCurrentY(a.number(0)); return none(); });
    define(m, "getcury", "", "y = getcury(): the current height (mm).",
           [](A) { return py::object(py::float_(world().currentY())); });
    define(m, "avoidwalkcol", "onoff | range fov gap freq sleep",
           "avoidwalkcol(onoff, [range, fov, gap, freq, sleep]): a walker waits for another walking ahead "
           "(defaults 1400 mm, 10 degrees, 700 mm, every 3 frames, 5 frames).",
           [none](A a) {
               world().setAvoidance({a.flag(0), a.number(1, 1400), a.number(2, 10), a.number(3, 700),
                                     a.integer(4, 3), a.integer(5, 5)});
               return none();
           });
    define(m, "reset", "", "reset(): a new empty world with the same arguments (not in ACE).", [none](A) {
        if (current && current->inPythonFunc())
            throw AgError(AgError::Kind::Runtime, "reset: cannot be called from a PythonFunc: its world is running it");
        current.reset();
        world();
        return none();
    });

    // Virtual objects.
    define(m, "numvos", "", "n = numvos(): the number of actors and smart objects; their ids are 0 to n-1.",
           [](A) { return py::object(py::int_(world().objectCount())); });
    define(m, "vofind", "name", "vo = vofind(name): the id of the object or actor of that name, -1 if none.",
           [](A a) { return py::object(py::int_(world().find(a.text(0)))); });
    define(m, "voname", "vo", "name = voname(vo): its name.",
           [](A a) { return py::object(py::str(world().name(a.id(0)))); });
    define(m, "voisvh", "vo", "bool = voisvh(vo): whether vo is a virtual human.",
           [](A a) { return py::object(py::bool_(world().isActor(a.id(0)))); });
    define(m, "voisso", "vo", "bool = voisso(vo): whether vo is a smart object.",
           [](A a) { return py::object(py::bool_(world().isSmartObject(a.id(0)))); });
    define(m, "vosetpos", "vo x z | ox oz y oy",
           "vosetpos(vo, x, z, [ox, oz, y, oy]): puts vo at (x, y, z) facing (ox, oz) on the floor; y is the "
           "current y unless given, a facing (0, 0) keeps the one it has.",
           [none](A a) {
               world().setPlace(a.id(0), a.number(1), a.number(2), a.number(3), a.number(4),
                                a.given(5) ? std::optional(a.number(5)) : std::nullopt, a.number(6));
               return none();
           });
    define(m, "voseeable", "vo state", "voseeable(vo, state): whether actors perceive vo (all do at first).",
           [none](A a) { world().setSeeable(a.id(0), a.flag(1)); return none(); });
    define(m, "vogetpos", "vo", "p = vogetpos(vo): [x, z, ox, oz, y, oy].", [](A a) {
        const auto p = world().place(a.id(0));
        py::list place;
        for (const double v : {p.x, p.z, p.ox, p.oz, p.y, p.oy})
            place.append(v);
        return py::object(place);
    });
    define(m, "vogetlocalmat", "vo | jointid",
           "matrix = vogetlocalmat(vo, [jointid]): four rows, the translation in the last; of a joint (index or "
           "name) or a smart object's part, relative to its parent.",
           [](A a) { return py::object(rows(world().localMatrix(a.id(0), a.joint(1)))); });
    define(m, "vogetglobalmat", "vo | jointid",
           "matrix = vogetglobalmat(vo, [jointid]): as vogetlocalmat, relative to the world.",
           [](A a) { return py::object(rows(world().globalMatrix(a.id(0), a.joint(1)))); });

    // Actors.
    define(m, "vhnew", "| name inffile px pz ox oz",
           "vh = vhnew([name, inffile, px, pz, ox, oz]): an actor at (px, cury, pz) facing (ox, oz); inffile '' is "
           "the test actor, 'SOLID' a solid (kinematic) one.",
           [](A a) {
               return py::object(py::int_(world().newActor(a.text(0), a.text(1), a.number(2), a.number(3),
                                                           a.number(4), a.number(5))));
           });
    define(m, "vhwalk", "vh px pz | ox oz",
           "vhwalk(vh, px, pz, [ox, oz]): walks to (px, cury, pz), and turns to face (ox, oz) there if given.",
           [none](A a) {
               world().walk(a.id(0), a.number(1), a.number(2), a.number(3), a.number(4));
               return none();
           });
    define(m, "vhwalking", "vh", "bool = vhwalking(vh): whether vh is walking (or has a walk to start).",
           [](A a) { return py::object(py::bool_(world().walking(a.id(0)))); });
    define(m, "vhwalkspeed", "vh lin | ang",
           "vhwalkspeed(vh, lin, [ang]): mm per second walking, degrees per second turning; 0 keeps one.",
           [none](A a) { world().setWalkSpeed(a.id(0), a.number(1), a.number(2)); return none(); });
    define(m, "vhlook", "vh x z | y", "vhlook(vh, x, z, [y]): looks at (x, y, z), y 1600 unless given.",
           [none](A a) { world().look(a.id(0), a.number(1), a.number(2), a.number(3, 1600)); return none(); });
    define(m, "vhstop", "vh action_name | face_decay",
           "ok = vhstop(vh, action_name): stops 'walk', 'look' or a keyframe; whether it was going on.",
           [](A a) {
               a.number(2);  // accepted, as ACE's faces are not there
               return py::object(py::bool_(world().stop(a.id(0), a.text(1))));
           });
    define(m, "vhperceive", "vh | range fov",
           "l = vhperceive(vh, [range, fov]): the ids vh perceives within range (mm) and the field of view "
           "(degrees) around its facing; -1 keeps the last (10000 and 120 at first).",
           [](A a) {
               py::list seen;
               for (const int vo : world().perceive(a.id(0), a.number(1, -1), a.number(2, -1)))
                   seen.append(vo);
               return py::object(seen);
           });
    define(m, "vhloadkf", "vh keyframe_name trk_file",
           "vhloadkf(vh, keyframe_name, trk_file): loads a BVH clip recorded on the actor's skeleton.",
           [none](A a) { world().loadKeyframe(a.id(0), a.text(1), a.file(2)); return none(); });
    define(m, "vhplay", "vh keyframe_name", "vhplay(vh, keyframe_name): plays a loaded clip in place.",
           [none](A a) { world().play(a.id(0), a.text(1)); return none(); });
    define(m, "vhplaying", "vh keyframe_name", "bool = vhplaying(vh, keyframe_name): whether it plays that clip.",
           [](A a) { return py::object(py::bool_(world().playing(a.id(0), a.text(1)))); });
    define(m, "souselook", "yes_or_no", "souselook(yes_or_no): whether actors look at what their hand works on.",
           [none](A a) { world().useLook(a.flag(0)); return none(); });

    // Smart objects.
    define(m, "sopath", "path", "sopath(path): the folder relative .so names are looked for in first.",
           [none](A a) { world().setSoPath(a.file(0)); return none(); });
    define(m, "sonew", "name sofile | px pz ox oz",
           "so = sonew(name, sofile, [px, pz, ox, oz]): a smart object at (px, cury, pz) facing (ox, oz).",
           [](A a) {
               return py::object(py::int_(world().newSmartObject(a.text(0), a.file(1), a.number(2), a.number(3),
                                                                 a.number(4), a.number(5))));
           });
    define(m, "sointeract", "so vh | bhname bhindex",
           "sointeract(so, vh, [bhname, bhindex]): vh performs an interaction: by index when bhindex >= 0, else "
           "by name, else the first available.",
           [none](A a) { world().interact(a.id(0), a.id(1), a.text(2), a.integer(3)); return none(); });
    define(m, "sointeracting", "so | vh",
           "bool = sointeracting(so, [vh]): whether vh (anyone, without vh) has an interaction with so going on.",
           [](A a) { return py::object(py::bool_(world().interacting(a.id(0), a.id(1)))); });
    define(m, "sowait", "so", "sowait(so): plays frames until so's interactions are done.",
           [none](A a) { world().wait(a.id(0)); return none(); });
    define(m, "soexec", "so | bhindex bhname",
           "soexec(so, [bhindex, bhname]): an interaction of the object alone, as sointeract chooses it.",
           [none](A a) { world().exec(a.id(0), a.integer(1), a.text(2)); return none(); });
    define(m, "sogetcur", "", "so = sogetcur(): the smart object whose PythonFunc ran last, -1 if none.",
           [](A) { return py::object(py::int_(world().current())); });
    define(m, "sonumbhs", "so", "n = sonumbhs(so): the number of so's interactions.",
           [](A a) { return py::object(py::int_(world().interactionCount(a.id(0)))); });
    define(m, "sobhname", "so bhid", "s = sobhname(so, bhid): the name of interaction bhid.",
           [](A a) { return py::object(py::str(world().interactionName(a.id(0), a.integer(1)))); });
    define(m, "sonumvars", "so", "n = sonumvars(so): the number of so's variables.",
           [](A a) { return py::object(py::int_(world().variableCount(a.id(0)))); });
    define(m, "sovarname", "so varid", "s = sovarname(so, varid): the name of variable varid.",
           [](A a) { return py::object(py::str(world().variableName(a.id(0), a.integer(1)))); });
    define(m, "sogetvar", "so varid | varname",
           "f = sogetvar(so, varid, [varname]): a variable's value; by name when varid < 0.",
           [](A a) { return py::object(py::float_(world().variable(a.id(0), a.integer(1), a.text(2)))); });

    // What soview shows; headless they are only kept.
    define(m, "viewfloor", "onoff", "viewfloor(onoff): the floor shown or not (soview).",
           [none](A a) { world().showFloor(a.flag(0)); return none(); });
    define(m, "viewaxis", "onoff", "viewaxis(onoff): the axes shown or not (soview).",
           [none](A a) { world().showAxis(a.flag(0)); return none(); });
    define(m, "setcamera", "vx vy vz fx fy fz | roll fovx fovy",
           "setcamera(vx, vy, vz, fx, fy, fz, [roll, fovx, fovy]): the viewpoint and the focus (soview).",
           [none](A a) {
               world().setCamera({runtime::Vector(a.number(0), a.number(1), a.number(2)),
                                  runtime::Vector(a.number(3), a.number(4), a.number(5)), a.number(6, 0),
                                  a.number(7, 45), a.number(8, -1)});
               return none();
           });
    define(m, "setlight", "id x y z r g b",
           "setlight(id, x, y, z, r, g, b): light 0 or 1, its direction and colour in [0, 1] (soview).",
           [none](A a) {
               world().setLight(a.integer(0), runtime::Vector(a.number(1), a.number(2), a.number(3)),
                                runtime::Vector(a.number(4), a.number(5), a.number(6)));
               return none();
           });
}

}  // namespace somod::python
