#pragma once
// The one place the GLES 3.0 headers are included; everything else includes this.
#include <GLES3/gl3.h>
#include <GLES2/gl2ext.h>
