#pragma once
// Internal to the Python module: the model as scene.cpp's bindings see it. Views of nodes and materials
// that stay valid across edits, conversions between Python values and the model's, and the art-direction
// operations (presets, painting, keys, parameters), each through the scene's Editor.
#include "easel_py.h"

#include "io/preset/preset_file.h"
#include "style/style.h"

#include <pybind11/numpy.h>

#include <optional>
#include <string>
#include <vector>

namespace easel::py {

struct NodeRef {
    ScenePtr s;
    int index;
    Node& node() const {
        if (index < 0 || static_cast<size_t>(index) >= s->scene->nodes.size())
            fail("node " + std::to_string(index) +
                 " no longer exists (nodes were deleted; look it up again)");
        return s->scene->nodes[static_cast<size_t>(index)];
    }
};

struct MaterialRef {
    ScenePtr s;
    int index;
    Material& material() const {
        if (index < 0 || static_cast<size_t>(index) >= s->scene->materials.size())
            fail("material " + std::to_string(index) + " no longer exists");
        return s->scene->materials[static_cast<size_t>(index)];
    }
};

struct StyleParams {
    ScenePtr s;
};

struct MaterialParams {
    ScenePtr s;
    int index;
};

// The selection for the length of one edit: Editor's flood, reset, dab and paint keys act on it.
class TemporarySelection {
  public:
    TemporarySelection(Editor& e, std::vector<int> nodes) : editor_(e), saved_(e.selection()) {
        editor_.setSelection(std::move(nodes));
    }
    ~TemporarySelection() { editor_.setSelection(saved_); }
    TemporarySelection(const TemporarySelection&) = delete;
    TemporarySelection& operator=(const TemporarySelection&) = delete;

  private:
    Editor& editor_;
    std::vector<int> saved_;
};

// The node's transform as translation, rotation and scale (a matrix is decomposed), for editing one of them.
Transform trsOf(Transform t);

const StyleDecl& activeStyle(const Scene& scene);

const ParamDecl& styleDecl(const Scene& scene, const std::string& name);

const ParamDecl& materialDecl(const Material& m, int index, const std::string& name);

pyb::object valueOr(const ParamValues& values, const ParamDecl& decl);

pyb::tuple vec3(const glm::vec3& v);

glm::vec3 toVec3(const pyb::handle& h, const char* what);

pyb::array_t<float> matrixArray(const glm::mat4& m);

glm::mat4 toMatrix(const pyb::handle& h);

std::vector<int> meshNodes(const Scene& scene);

// `nodes`: None, a name or a list of names.
std::vector<int> nodeList(const Scene& scene, const pyb::object& nodes);

int nodeIndex(const Scene& scene, const pyb::object& node);

Interpolation parseInterp(const std::string& s);

std::optional<ControlMap> parseMap(const pyb::object& map);

// "style", or "material:<i>" for a material given by index or name.
std::string keyTarget(const Scene& scene, const pyb::object& material);

const ParamDecl* keyDecl(const Scene& scene, const std::string& target, const std::string& name);

pyb::object plainValue(const ParamValue& v);

pyb::dict noiseDict(const NoiseFx& n);

// NoiseFX settings through their declarations (noiseParams): the given fields change, the others stay.
NoiseFx editedNoise(NoiseFx n, const pyb::object& enabled, const pyb::object& space, const pyb::object& scale,
                    const pyb::object& intensity, const pyb::object& shift);

// A preset file path (anything with a '/' or ending in .json), or the id of a preset in the user's or the
// shipped library ("wet-on-wet").
std::string presetPath(const std::string& spec, PresetType type);

std::vector<std::string> presetIds(PresetType type);

void applyStylePresetTo(PyScene& s, const std::string& spec);

// The preset on each material, as the Material panel applies it, as one undo step.
void applyMaterialPresetTo(PyScene& s, const std::string& spec, const std::vector<int>& materials);

size_t nodeVertexCount(const Scene& scene, const Node& n);

void requireMesh(const Scene& scene, const Node& n);

// The node's painted values of one channel, one per vertex (0 where nothing is painted).
pyb::array_t<float> paintedValues(const Scene& scene, const Node& n, ControlChannel c);

pyb::array_t<float> positions(const Scene& scene, int node, bool world);

// node.paint(channel, values, vertices=None, mode="set"): vertices are indices, a boolean mask over the
// node's vertices, or None (every vertex).
void paintNode(PyScene& s, int node, const std::string& channel, const pyb::object& values,
               const pyb::object& vertices, const std::string& mode);

// A brush dab at a world position: the scene's Editor::dabAt with the brush set from the arguments.
size_t dab(PyScene& s, const pyb::object& position, double radius, const std::string& channel, double value,
           double strength, const std::string& mode, const std::string& falloff, const pyb::object& node,
           bool frontFaces, const pyb::object& eye, const std::string& mirror);

void maybeSetFrame(PyScene& s, const pyb::object& frame);

// nodes=None: every node whose mesh is painted or keyed.
std::vector<int> keyNodes(const Scene& scene, const pyb::object& nodes);

pyb::list paramKeys(const Scene& scene);

pyb::list paintKeys(const Scene& scene);

std::vector<std::string> styleParamNames(const Scene& scene);

void setStyleParam(PyScene& s, const std::string& name, const pyb::handle& value);

void setMaterialParam(PyScene& s, int index, const std::string& name, const pyb::handle& value);

std::string describeScene(const PyScene& s);

} // namespace easel::py
