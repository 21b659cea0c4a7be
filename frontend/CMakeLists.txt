# frontend: names, values with units, loops, submodels, mirrors, imports, lowering to IR.
sinew_library(NAME frontend
  SOURCES compile.cpp units.cpp eval.cpp eval_ops.cpp eval_funcs.cpp laws.cpp statements.cpp
          names.cpp nodes_elements.cpp links.cpp language.cpp commands.cpp instances.cpp
          mirrors.cpp imports.cpp resolve.cpp arguments.cpp
  DEPS sinew::support sinew::grammar sinew::ir)
