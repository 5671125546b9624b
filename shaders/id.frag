// paprsek ID pass: writes the object ID into the R32UI target.
#version 450 core

flat in uint vObjectId;
layout(location = 0) out uint outId;

void main() { outId = vObjectId; }
