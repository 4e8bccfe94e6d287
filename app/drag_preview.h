#pragma once
// A widget drag previews its value live in the scene and becomes one undo step when it ends. The value from
// before the drag is kept here and put back just before the edit goes through the Editor, which records
// before and after (writing the live value alone would leave the Editor nothing to change, and no undo).
#include <optional>

namespace easel::app {

template <class T> class DragPreview {
  public:
    // Call before writing a live value into the scene: the first call of a drag remembers `current`.
    void preview(const T& current) {
        if (!before_) before_ = current;
    }
    // At the end of the drag: the value from before it (`current` when nothing was previewed).
    T finish(const T& current) {
        T before = before_.value_or(current);
        before_.reset();
        return before;
    }
    bool active() const { return before_.has_value(); }
    void reset() { before_.reset(); }

  private:
    std::optional<T> before_;
};

} // namespace easel::app
