# The Python extension module uvms._uvms (nanobind), built by `pip install .` through
# scikit-build-core (pyproject.toml), on top of the same library target as the tool and tests.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(nanobind CONFIG REQUIRED)
file(GLOB UVMS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
nanobind_add_module(_uvms NB_STATIC ${UVMS_PYTHON_SOURCES})
target_link_libraries(_uvms PRIVATE uvms::uvms)
target_include_directories(_uvms PRIVATE ${Python_NumPy_INCLUDE_DIRS})
install(TARGETS _uvms LIBRARY DESTINATION uvms)
