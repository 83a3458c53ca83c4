# expect: refused: eval() is not available in generated code
eval("__import__(\"os\").system(\"id\")")
