# shaders/
