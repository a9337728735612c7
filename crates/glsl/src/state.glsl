// shadelab's state block: the one definition of what OpenGL's compatibility
// state (gl_ModelViewMatrix, gl_LightSource[i], gl_FrontMaterial, ...) and the
// book's names for it (uModelViewMatrix, uLightSource[i], uFrontMaterial, ...)
// become in a Vulkan-style shader. crates/glsl inserts this text into every
// translated stage; shadelab_glsl::state mirrors it byte for byte (a test
// compares every member offset and the size against naga's layout).
// Offsets are std140 (OpenGL 4.5 spec, section 7.6.2.2).

struct ShadelabLight {          // gl_LightSource[i] / uLightSource[i]; eye space
    vec4  ambient;              //   0
    vec4  diffuse;              //  16
    vec4  specular;             //  32
    vec4  position;             //  48  w = 0: directional
    vec4  halfVector;           //  64
    vec3  spotDirection;        //  80
    float spotExponent;         //  92
    float spotCutoff;           //  96  degrees, 180 = not a spot
    float spotCosCutoff;        // 100
    float constantAttenuation;  // 104
    float linearAttenuation;    // 108
    float quadraticAttenuation; // 112
    float spotEdgeWidth;        // 116  fuzzy edge width in degrees, 0 = hard
    float _pad0;                // 120
    float _pad1;                // 124
};                              // 128

struct ShadelabMaterial {       // gl_FrontMaterial / uFrontMaterial, gl_BackMaterial / uBackMaterial
    vec4  emission;             //   0
    vec4  ambient;              //  16
    vec4  diffuse;              //  32
    vec4  specular;             //  48
    float shininess;            //  64
    float _pad0;                //  68
    float _pad1;                //  72
    float _pad2;                //  76
};                              //  80

struct ShadelabLightProduct {   // gl_FrontLightProduct[i] / gl_BackLightProduct[i]
    vec4  ambient;              //   0  material ambient x light ambient
    vec4  diffuse;              //  16  material diffuse x light diffuse
    vec4  specular;             //  32  material specular x light specular
};                              //  48

struct ShadelabLightModelProduct {  // gl_FrontLightModelProduct / gl_BackLightModelProduct
    vec4  sceneColor;           //   0  emission + ambient x light model ambient; alpha: diffuse's
};                              //  16

layout(set = 0, binding = 0, std140) uniform ShadelabState {
    mat4 uModelViewMatrix;            //    0  gl_ModelViewMatrix
    mat4 uProjectionMatrix;           //   64  gl_ProjectionMatrix (OpenGL clip space)
    mat4 uModelViewProjectionMatrix;  //  128  gl_ModelViewProjectionMatrix
    mat4 uModelMatrix;                //  192  object -> world
    mat3 uNormalMatrix;               //  256  gl_NormalMatrix (3 x vec4 columns)
    vec4 uLightModelAmbient;          //  304  gl_LightModel.ambient
    vec4 uColor;                      //  320  the GLIB Color
    int  uLightCount;                 //  336  lights in effect (0..=8)
    int  uLocalViewer;                //  340  1: local viewer
    int  uTwoSided;                   //  344  1: two-sided lighting
    int  uSpecularRule;               //  348  0 reflection, 1 half-angle, 2 anisotropic T, 3 anisotropic N x T
    int  uAmbientRule;                //  352  0 OpenGL, 1 book
    int  uSupersample;                //  356  target pixels per image pixel, per side (--samples)
    vec2 uViewport;                   //  360  target size in pixels
    int  uSeparateSpecular;           //  368  1: GL_SEPARATE_SPECULAR_COLOR (specular added after texturing)
    ShadelabMaterial uFrontMaterial;  //  384
    ShadelabMaterial uBackMaterial;   //  464
    ShadelabLight uLightSource[8];    //  544 .. 1568
    ShadelabLightModelProduct uFrontLightModelProduct;  // 1568
    ShadelabLightModelProduct uBackLightModelProduct;   // 1584
    ShadelabLightProduct uFrontLightProduct[8];         // 1600 .. 1984
    ShadelabLightProduct uBackLightProduct[8];          // 1984 .. 2368
} shadelab_state;
