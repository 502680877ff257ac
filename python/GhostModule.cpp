// The Python module `ghost`: the framework the programs use, for scripts and notebooks (README "Scripting in
// Python"). Devices, scenes and graphs are the framework's own; a Renderer renders as ghost-render does
// (ScriptRenderer.h), compare() is ghost-compare's run, mape() / relmse() measure through the ErrorMeasure pass.
// Every ghost::Error becomes ghost.Error with the programs' message; the GIL is released while the GPU works.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "Evaluator.h"
#include "GitCommit.h"
#include "PassLibrary.h"
#include "RunComparison.h"
#include "ScriptRenderer.h"
#include "ScriptScene.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/JsonReader.h"
#include "graph/GraphFile.h"
#include "graph/PassRegistry.h"

namespace py = pybind11;
using namespace ghost;
using script::ScriptRenderer;
using script::ScriptScene;

namespace {

PyObject* gErrorType = nullptr;

// ---- values between Python and the framework's JSON properties -------------------------------------------------

nlohmann::json toJson(py::handle v, const std::string& what) {
    if (v.is_none()) return nullptr;
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
    if (py::isinstance<py::int_>(v)) {
        int overflow = 0;
        const long long i = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
        if (!overflow) return int64_t(i);
        const unsigned long long u = overflow > 0 ? PyLong_AsUnsignedLongLong(v.ptr()) : 0;
        if (overflow > 0 && !PyErr_Occurred()) return uint64_t(u);
        PyErr_Clear();
        fail(what, ": the integer ", py::str(v).cast<std::string>(), " is out of range (64 bits)");
    }
    if (py::isinstance<py::float_>(v)) {
        const double d = v.cast<double>();
        if (!std::isfinite(d)) fail(what, ": expected a finite number, got ", py::str(v).cast<std::string>());
        return d;
    }
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (py::isinstance<py::dict>(v)) {
        nlohmann::json o = nlohmann::json::object();
        for (auto [k, x] : py::reinterpret_borrow<py::dict>(v)) o[py::str(k).cast<std::string>()] = toJson(x, what);
        return o;
    }
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) || py::isinstance<py::array>(v)) {
        nlohmann::json a = nlohmann::json::array();
        for (py::handle x : v) a.push_back(toJson(x, what));
        return a;
    }
    if (py::hasattr(v, "__index__")) return toJson(py::int_(py::reinterpret_borrow<py::object>(v)), what);
    if (py::hasattr(v, "__float__")) return toJson(py::float_(py::reinterpret_borrow<py::object>(v)), what);
    fail(what, ": expected a number, bool, string, list or dict, got a value of type '",
         py::str(py::type::of(v).attr("__name__")).cast<std::string>(), "'");
}

py::object toPython(const nlohmann::json& j) {
    switch (j.type()) {
        case nlohmann::json::value_t::null: return py::none();
        case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
        case nlohmann::json::value_t::number_integer: return py::int_(j.get<int64_t>());
        case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<uint64_t>());
        case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
        case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
        case nlohmann::json::value_t::array: {
            py::list l;
            for (const auto& x : j) l.append(toPython(x));
            return l;
        }
        case nlohmann::json::value_t::object: {
            py::dict d;
            for (const auto& [k, x] : j.items()) d[py::str(k)] = toPython(x);
            return d;
        }
        default: return py::none();
    }
}

template <typename Map>
py::dict toDict(const Map& m) {
    py::dict d;
    for (const auto& [k, v] : m) d[py::str(k)] = v;
    return d;
}

// ---- images --------------------------------------------------------------------------------------------------

py::array_t<float> toArray(Image image) {
    auto* owned = new std::vector<float>(std::move(image.rgba));
    py::capsule free(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
    return py::array_t<float>({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(4)}, owned->data(),
                              free);
}

// An (H, W, 4) or (H, W, 3) array of numbers as an image (alpha 1 when absent).
Image toImage(const py::object& obj, const std::string& what) {
    py::array_t<float, py::array::c_style | py::array::forcecast> a;
    try {
        a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(obj);
    } catch (const py::error_already_set&) {
        a = {};
    }
    if (!a || a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4) || a.shape(0) == 0 || a.shape(1) == 0) {
        std::string shape = "not an array of numbers";
        if (a) {
            shape = "shape (";
            for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
            shape += a.ndim() == 1 ? ",)" : ")";
        }
        fail(what, ": expected an image array of shape (height, width, 4) or (height, width, 3), got ", shape);
    }
    Image img(uint32_t(a.shape(1)), uint32_t(a.shape(0)), 1.f);
    const py::ssize_t c = a.shape(2);
    auto r = a.unchecked<3>();
    for (py::ssize_t y = 0; y < a.shape(0); ++y)
        for (py::ssize_t x = 0; x < a.shape(1); ++x)
            for (py::ssize_t k = 0; k < c; ++k) img.pixel(uint32_t(x), uint32_t(y))[k] = r(y, x, k);
    return img;
}

// ---- devices -------------------------------------------------------------------------------------------------

struct PyDevice {
    gpu::DevicePtr device;
};

// The device of calls that take none (pass_types, mape, relmse): the default one, made at first use.
gpu::DevicePtr defaultDevice() {
    static gpu::DevicePtr device;
    if (!device) device = gpu::Device::create({});
    return device;
}

gpu::DevicePtr deviceOr(const std::shared_ptr<PyDevice>& d) {
    return d ? d->device : defaultDevice();
}

// ---- graphs --------------------------------------------------------------------------------------------------

struct PyGraph {
    graph::RenderGraph graph;
};

py::dict passDict(const graph::RenderGraph& g, const graph::PassNode& n) {
    py::dict d;
    d["name"] = n.name;
    d["type"] = n.type;
    d["properties"] = toPython(g.currentProperties(n).json());
    return d;
}

py::dict passTypes(const std::shared_ptr<PyDevice>& d) {
    const gpu::DevicePtr device = deviceOr(d);
    py::dict out;
    for (const auto& info : graph::PassRegistry::global().list()) {
        py::dict t;
        t["description"] = info.description;
        py::dict props;
        try {
            std::unique_ptr<graph::RenderPass> pass;
            {
                py::gil_scoped_release release;
                pass = info.factory(device, Properties());
            }
            const nlohmann::json defaults = pass->properties().json();
            for (const std::string& name : pass->propertyNames()) {
                py::dict p;
                const PropertyList::Property* decl = pass->propertyList().find(name);
                p["doc"] = decl ? decl->description() : "";
                p["choices"] = decl ? decl->choices() : std::vector<std::string>{};
                p["default"] = defaults.contains(name) ? toPython(defaults[name]) : py::none();
                props[py::str(name)] = p;
            }
        } catch (const Error& e) {
            t["note"] = std::string("its properties need a graph to be listed: ") + e.what();
        }
        t["properties"] = props;
        out[py::str(info.type)] = t;
    }
    return out;
}

// ---- renderer ------------------------------------------------------------------------------------------------

class PyRenderer {
public:
    PyRenderer(std::shared_ptr<PyDevice> device, std::shared_ptr<ScriptScene> scene, const PyGraph& g,
               std::optional<std::pair<uint32_t, uint32_t>> res, uint32_t seed, double fps, uint32_t warmup)
        : mDevice(std::move(device)) {
        if (!mDevice) fail("Renderer: device: expected a ghost.Device, got None");
        script::RendererSettings s;
        if (res) s.res = Resolution{res->first, res->second};
        s.seed = seed;
        s.fps = fps;
        s.warmup = warmup;
        py::gil_scoped_release release;
        mRenderer = std::make_unique<ScriptRenderer>(mDevice->device, std::move(scene), g.graph, s);
    }

    uint32_t render(uint32_t frames, bool progress) {
        // Ctrl-C is seen between frames: the frames done stay, the GPU is waited for, KeyboardInterrupt is raised.
        bool interrupted = false;
        auto check = [&] {
            py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) interrupted = true;
            return interrupted;
        };
        uint32_t done;
        {
            py::gil_scoped_release release;
            done = mRenderer->render(frames, progress, check);
        }
        if (interrupted) throw py::error_already_set();
        for (const std::string& w : mRenderer->warnings())
            if (PyErr_WarnEx(PyExc_RuntimeWarning, w.c_str(), 1) != 0) throw py::error_already_set();
        return done;
    }

    template <typename F>
    auto unlocked(F f) {
        py::gil_scoped_release release;
        return f(*mRenderer);
    }

    ScriptRenderer& r() { return *mRenderer; }
    std::shared_ptr<PyDevice> device() const { return mDevice; }

private:
    std::shared_ptr<PyDevice> mDevice;  // kept alive as long as the renderer
    std::unique_ptr<ScriptRenderer> mRenderer;
};

// ---- comparison and measures ---------------------------------------------------------------------------------

std::vector<std::string> strings(const py::object& v, const char* what) {
    if (py::isinstance<py::str>(v)) return {v.cast<std::string>()};
    std::vector<std::string> out;
    for (py::handle x : v) {
        if (!py::isinstance<py::str>(x)) fail(what, ": expected a string or a list of strings");
        out.push_back(x.cast<std::string>());
    }
    return out;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
}

double measure(const py::object& image, const py::object& reference, const std::shared_ptr<PyDevice>& d, bool mape) {
    const Image x = toImage(image, mape ? "mape: image" : "relmse: image");
    const Image r = toImage(reference, mape ? "mape: reference" : "relmse: reference");
    if (x.width != r.width || x.height != r.height)
        fail(mape ? "mape" : "relmse", ": the image is ", x.width, "x", x.height, ", the reference ", r.width, "x",
             r.height, "; expected the same size");
    const gpu::DevicePtr device = deviceOr(d);
    py::gil_scoped_release release;
    // One evaluator (its small graph compiled) per device and size.
    static std::mutex mutex;
    static std::map<std::tuple<gpu::Device*, uint32_t, uint32_t>, std::unique_ptr<compare::Evaluator>> evaluators;
    std::lock_guard lock(mutex);
    auto& e = evaluators[{device.get(), x.width, x.height}];
    if (!e) e = std::make_unique<compare::Evaluator>(device, Resolution{x.width, x.height}, 0.f);
    const compare::Evaluation ev = e->evaluate(x, r);
    return mape ? ev.mape : ev.relMse;
}

}  // namespace

PYBIND11_MODULE(ghost, m) {
    m.doc() = "Ghost ReSTIR's render-graph framework from Python: devices, scenes, graphs, renders as numpy arrays, "
              "comparisons (README 'Scripting in Python').";
    passes::registerBuiltinPasses();

    static py::exception<Error> error(m, "Error");
    gErrorType = error.ptr();
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const py::error_already_set&) {
            throw;
        } catch (const py::builtin_exception&) {
            throw;
        } catch (const Error& e) {
            PyErr_SetString(gErrorType, e.what());
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const std::exception& e) {  // a failure without a message of ours: still ghost.Error, never an abort
            PyErr_SetString(gErrorType, (std::string("unexpected error: ") + e.what()).c_str());
        }
    });
    m.attr("__version__") = GHOST_GIT_COMMIT;

    m.def("devices", &gpu::Device::listDevices, "The Vulkan devices present, one description each.");

    py::class_<PyDevice, std::shared_ptr<PyDevice>>(m, "Device", "A Vulkan device (the programs' --device, --validation).")
        .def(py::init([](std::optional<std::string> name, bool validation) {
                 gpu::DeviceDesc desc;
                 desc.nameFilter = name.value_or("");
                 desc.validation = validation;
                 py::gil_scoped_release release;
                 return std::make_shared<PyDevice>(PyDevice{gpu::Device::create(desc)});
             }),
             py::arg("name") = py::none(), py::arg("validation") = false,
             "The device whose name contains `name` (else GHOST_DEVICE, else the best one); validation turns the "
             "Vulkan validation layers on and counts their messages.")
        .def_property_readonly("name", [](const PyDevice& d) { return d.device->info().name; })
        .def_property_readonly("summary", [](const PyDevice& d) { return d.device->info().summary(); })
        .def_property_readonly("validation", [](const PyDevice& d) { return d.device->validationEnabled(); })
        .def_property_readonly("validation_messages",
                               [](const PyDevice& d) { return d.device->validationMessageCount(); })
        .def("__repr__", [](const PyDevice& d) { return "<ghost.Device '" + d.device->info().name + "'>"; });

    py::class_<ScriptScene, std::shared_ptr<ScriptScene>>(m, "Scene", "A scene file (scenes/README.md).")
        .def_static("load", [](const std::string& path) { return ScriptScene::load(path); }, py::arg("path"),
                    "Parses a scene file (errors name the file and the key); it is loaded onto a device by the first "
                    "Renderer that uses it.")
        .def_property_readonly("path", &ScriptScene::path)
        .def_property_readonly("resolution",
                               [](const ScriptScene& s) { return std::make_pair(s.fileResolution().width, s.fileResolution().height); },
                               "render.resolution of the file (a Renderer's default)")
        .def_property(
            "time", [](const ScriptScene& s) { return s.time(); },
            [](ScriptScene& s, std::optional<double> t) { s.setTime(t); },
            "The instant every frame renders at (ghost-render --time); None: frame f at f / fps.")
        .def_property(
            "camera", [](const ScriptScene& s) { return toPython(s.cameraJson()); },
            [](ScriptScene& s, const py::object& c) { s.setCameraJson(toJson(c, "camera")); },
            "The camera as the scene file's 'camera' object: position, target, up, fovY, keyframes. Assign a "
            "whole dict (read, change, assign back); a new camera is a cut for the renderers using the scene.")
        .def_property(
            "keyframes", [](const ScriptScene& s) { return toPython(s.keyframesJson()); },
            [](ScriptScene& s, const py::object& k) { s.setKeyframesJson(toJson(k, "keyframes")); },
            "The camera's keyframes: a list of {'time', 'position', 'target'} (times increasing).")
        .def("__repr__", [](const ScriptScene& s) { return "<ghost.Scene '" + s.path() + "'>"; });

    py::class_<PyGraph, std::shared_ptr<PyGraph>>(m, "Graph", "A render graph (graphs/*.json), loaded or built in code.")
        .def(py::init([](const std::string& name) { return std::make_shared<PyGraph>(PyGraph{graph::RenderGraph(name)}); }),
             py::arg("name") = "graph")
        .def_static("load", [](const std::filesystem::path& path) {
            return std::make_shared<PyGraph>(PyGraph{graph::loadGraph(path)});
        }, py::arg("path"))
        .def_static("from_json", [](const std::string& text, const std::string& label) {
            return std::make_shared<PyGraph>(PyGraph{graph::graphFromJson(parseJsonText(text, label), label)});
        }, py::arg("text"), py::arg("label") = "graph text")
        .def("add_pass", [](PyGraph& g, const std::string& type, const std::string& name, const py::kwargs& props) {
            if (!graph::PassRegistry::global().find(type))
                fail(g.graph.label(), ": pass '", name, "': unknown type '", type, "' (types: ",
                     graph::PassRegistry::global().typeNames(), ")");
            g.graph.addPass(name, type, Properties(toJson(props, g.graph.label() + ": pass '" + name + "'")));
        }, py::arg("type"), py::arg("name"), "Adds a pass; keyword arguments are its properties.")
        .def("add_edge", [](PyGraph& g, const std::string& from, const std::string& to) { g.graph.addEdge(from, to); },
             py::arg("src"), py::arg("dst"), "'A.out' -> 'B.in' (fields), or 'A' -> 'B' (order only).")
        .def("add_history_edge",
             [](PyGraph& g, const std::string& from, const std::string& to) { g.graph.addEdge(from, to, true); },
             py::arg("src"), py::arg("dst"), "dst reads what src held at the end of the previous frame.")
        .def("mark_output", [](PyGraph& g, const std::string& field) { g.graph.markOutput(field); }, py::arg("field"),
             "Marks 'Pass.field' as an output (the first marked is the display output).")
        .def("save", [](const PyGraph& g, const std::filesystem::path& path) { graph::saveGraph(g.graph, path); },
             py::arg("path"), "Writes the graph file (the layout graphs/ holds; load -> save reproduces it).")
        .def("to_json", [](const PyGraph& g) { return graph::graphToText(g.graph); }, "The text save() writes.")
        .def_property("name", [](const PyGraph& g) { return g.graph.name(); },
                      [](PyGraph& g, const std::string& n) { g.graph.setName(n); })
        .def_property("description", [](const PyGraph& g) { return g.graph.description(); },
                      [](PyGraph& g, const std::string& d) { g.graph.setDescription(d); })
        .def_property_readonly("passes", [](const PyGraph& g) {
            py::list l;
            for (const auto& n : g.graph.passes()) l.append(passDict(g.graph, n));
            return l;
        })
        .def_property_readonly("edges", [](const PyGraph& g) {
            py::list l;
            for (const auto& e : g.graph.edges()) {
                py::dict d;
                d["from"] = e.from();
                d["to"] = e.to();
                d["history"] = e.history;
                l.append(d);
            }
            return l;
        })
        .def_property_readonly("outputs", [](const PyGraph& g) {
            std::vector<std::string> out;
            for (const auto& o : g.graph.outputs()) out.push_back(o.str());
            return out;
        })
        .def("__repr__", [](const PyGraph& g) { return "<ghost.Graph '" + g.graph.name() + "'>"; });

    m.def("pass_types", &passTypes, py::arg("device") = nullptr,
          "Every pass type: its description and properties (doc, default, choices).");

    py::class_<PyRenderer>(m, "Renderer", "Renders a graph on a scene as ghost-render does.")
        .def(py::init<std::shared_ptr<PyDevice>, std::shared_ptr<ScriptScene>, const PyGraph&,
                      std::optional<std::pair<uint32_t, uint32_t>>, uint32_t, double, uint32_t>(),
             py::arg("device"), py::arg("scene"), py::arg("graph"), py::arg("resolution") = py::none(),
             py::arg("seed") = 0, py::arg("fps") = 24.0, py::arg("warmup") = 0,
             "scene may be None (graphs that need none); resolution (width, height) defaults to the scene's. The "
             "same seed and device give ghost-render's images bit for bit.")
        .def("set", [](PyRenderer& r, const std::string& key, const py::object& value) {
            const nlohmann::json v = toJson(value, "set " + key);
            r.unlocked([&](ScriptRenderer& s) { s.set(key, v); return 0; });
        }, py::arg("key"), py::arg("value"), "ghost-render's --set PASS.PROPERTY=VALUE; the next frame is frame 0.")
        .def("get", [](PyRenderer& r, const std::string& key) { return toPython(r.r().get(key)); }, py::arg("key"))
        .def("render", &PyRenderer::render, py::arg("frames") = 1, py::arg("progress") = true,
             "Renders more frames; returns how many. Ctrl-C stops between frames (KeyboardInterrupt).")
        .def("reset", [](PyRenderer& r) { r.unlocked([](ScriptRenderer& s) { s.reset(); return 0; }); },
             "Starts the frame sequence over: history and accumulation reset.")
        .def("output", [](PyRenderer& r, const std::string& name) {
            return toArray(r.unlocked([&](ScriptRenderer& s) { return s.output(name); }));
        }, py::arg("name"), "A marked output ('Pass.field') as float32 (height, width, 4), row 0 at the top.")
        .def_property_readonly("outputs", [](PyRenderer& r) { return r.r().outputs(); })
        .def("metrics", [](PyRenderer& r) { return toDict(r.unlocked([](ScriptRenderer& s) { return s.metrics(); })); },
             "The passes' metrics of the last frame, as 'Pass.metric'.")
        .def("profile", [](PyRenderer& r) { return toPython(r.unlocked([](ScriptRenderer& s) { return s.profile(); })); },
             "The profile capture (ghost-render --profile's layout) with 'passes': per pass its gpu_time and "
             "cpu_time records (ms per frame) and stats.")
        .def("save_outputs", [](PyRenderer& r, const std::filesystem::path& dir) {
            return r.unlocked([&](ScriptRenderer& s) { return s.saveOutputs(dir); });
        }, py::arg("dir"), "What ghost-render writes: <dir>/<Pass>.<field>.exr per output, a PNG of the first.")
        .def_property_readonly("frame", [](PyRenderer& r) { return r.r().frame(); }, "Frames since the start or reset().")
        .def_property_readonly("time", [](PyRenderer& r) { return r.r().lastFrameTime(); },
                               "The scene time of the last frame.")
        .def_property_readonly("resolution", [](PyRenderer& r) {
            return std::make_pair(r.r().resolution().width, r.r().resolution().height);
        })
        .def_property_readonly("device", &PyRenderer::device)
        .def_property_readonly("graph", [](PyRenderer& r) {
            return std::make_shared<PyGraph>(PyGraph{graph::graphFromJson(graph::graphToJson(r.r().graph()), r.r().graph().label())});
        }, "A copy of the graph as configured (after set()).");

    m.def("compare", [](const py::object& scenes, const py::object& graphs, const std::string& out,
                        std::pair<uint32_t, uint32_t> res, uint32_t frames, bool equalTime, std::optional<double> time,
                        double fps, const std::string& reference, uint32_t referenceSpp, const std::string& cache,
                        const py::object& sets, const py::object& referenceSets, double exposure, uint32_t seed,
                        const std::string& device) {
        compare::CompareOptions o;
        o.scenes = strings(scenes, "compare: scenes");
        o.graphs = joined(strings(graphs, "compare: graphs"));
        o.outDir = out;
        o.res = {res.first, res.second};
        o.frames = frames;
        o.equalFrames = !equalTime;
        o.timeGiven = time.has_value();
        o.time = float(time.value_or(-1.0));
        o.fps = float(fps);
        o.reference = reference;
        o.referenceSpp = referenceSpp;
        o.cacheDir = cache;
        o.sets = strings(sets, "compare: sets");
        o.referenceSets = strings(referenceSets, "compare: reference_sets");
        o.exposure = float(exposure);
        o.seed = seed;
        o.deviceName = device;
        const auto overrides = compare::checkOptions(o);
        compare::ComparisonOutcome outcome;
        {
            py::gil_scoped_release release;
            outcome = compare::runComparison(o, overrides, GHOST_GIT_COMMIT, false);
        }
        return toPython(outcome.results);
    }, py::arg("scenes"), py::arg("graphs") = std::vector<std::string>{"ghost_restir", "baseline", "null_scattering"},
       py::arg("out"), py::arg("resolution") = std::make_pair(160u, 90u), py::arg("frames") = 8,
       py::arg("equal_time") = true, py::arg("time") = py::none(), py::arg("fps") = 24.0, py::arg("reference") = "auto",
       py::arg("reference_spp") = 256, py::arg("cache") = "", py::arg("sets") = py::list(),
       py::arg("reference_sets") = py::list(), py::arg("exposure") = 0.0, py::arg("seed") = 0, py::arg("device") = "",
       "ghost-compare: the methods (graph names in graphs/ or files) on the scenes against a converged reference, at "
       "equal time (else equal frames); writes its files into `out` and returns what results.json holds.");

    m.def("mape", [](const py::object& a, const py::object& b, std::shared_ptr<PyDevice> d) { return measure(a, b, d, true); },
          py::arg("image"), py::arg("reference"), py::arg("device") = nullptr,
          "The ErrorMeasure pass's MAPE: mean over pixels and RGB of |x - r| / (r + 0.01).");
    m.def("relmse", [](const py::object& a, const py::object& b, std::shared_ptr<PyDevice> d) { return measure(a, b, d, false); },
          py::arg("image"), py::arg("reference"), py::arg("device") = nullptr,
          "The ErrorMeasure pass's relMSE: mean over pixels and RGB of (x - r)^2 / (r^2 + 0.01).");
    m.def("read_exr", [](const std::filesystem::path& path, const std::string& layer) { return toArray(readExr(path, layer)); },
          py::arg("path"), py::arg("layer") = "", "An EXR file as float32 (height, width, 4).");
    m.def("write_exr", [](const std::filesystem::path& path, const py::object& image) {
        writeExr(path, toImage(image, "write_exr: image"));
    }, py::arg("path"), py::arg("image"), "Writes a float EXR (as ghost-render's outputs).");
}
