# soview, the runtime viewer (docs/soview.md): the runtime's Scene played and drawn with the drawing
# library. Its window is a library that the GUI tests link.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
add_library(somod_viewer STATIC directhand.cpp interactionpanel.cpp pythonconsole.cpp pythonsession.cpp
            viewerpython.cpp viewersession.cpp viewerwindow.cpp)
# Hidden, as pybind11 asks of what holds its objects (pythonsession.cpp).
set_target_properties(somod_viewer PROPERTIES AUTOMOC ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(somod_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(somod_viewer PUBLIC somod::view Qt6::Widgets PRIVATE nlohmann_json::nlohmann_json somod::options)
# --script and the Python console: the interpreter built in, with aglib (runtime/python).
target_link_libraries(somod_viewer PRIVATE somod_aglib pybind11::embed)

add_executable(soview main.cpp)
target_link_libraries(soview PRIVATE somod_viewer somod::options)
install(TARGETS soview)
