#pragma once
// Mouse and keys of the interactive viewer (called by the frame loop in
// viewer_window.cpp once a frame): camera navigation in each view, the edits
// (drag a power circle, move a vertex, toggle a support), linked hovering,
// the view splitters and the keyboard shortcuts (docs/viewer.md).

struct GLFWwindow;

namespace voussoir::viewer {

struct ViewerApp;

// Drags, zoom, double-click fit and hover picking in the views; ImGui's mouse
// state must be in framebuffer pixels.
void handle_view_mouse(ViewerApp& app);

// The draggable gaps between the views (`gap` pixels wide).
void handle_splitters(ViewerApp& app, int gap);

// GLFW key callback: queues presses in app.pending_keys (the window's user pointer is the ViewerApp).
void key_callback(GLFWwindow* window, int key, int scancode, int action, int mods);

// Undo / redo, open / save / export, screenshots, fit, modes.
void handle_keys(ViewerApp& app);

}  // namespace voussoir::viewer
