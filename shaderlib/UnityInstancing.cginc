// UnityInstancing.cginc -- Prism shader library
//
// GPU instancing and single-pass stereo, both off: Prism draws one object
// and one eye per draw call, so every macro is what Unity's are without
// INSTANCING_ON and without stereo (a variant with INSTANCING_ON compiles and
// draws one instance per call). docs/SHADERLIB.md, "Instancing and stereo".

#if !defined(UNITY_INSTANCING_INCLUDED)
#define UNITY_INSTANCING_INCLUDED

#include "HLSLSupport.cginc"

// --- instance id: nothing to carry -----------------------------------------
#define UNITY_VERTEX_INPUT_INSTANCE_ID
#define UNITY_INSTANCE_ID
#define UNITY_SETUP_INSTANCE_ID(input)
#define UNITY_TRANSFER_INSTANCE_ID(input, output)
#define UNITY_GET_INSTANCE_ID(input) 0

// --- per-instance properties are ordinary uniforms --------------------------
#define UNITY_INSTANCING_BUFFER_START(name)
#define UNITY_INSTANCING_BUFFER_END(name)
#define UNITY_INSTANCING_CBUFFER_START(name)
#define UNITY_INSTANCING_CBUFFER_END
#define UNITY_DEFINE_INSTANCED_PROP(type, name) type name;
#define UNITY_ACCESS_INSTANCED_PROP(arrayName, name) name

// --- stereo: one eye ---------------------------------------------------------
#define UNITY_VERTEX_OUTPUT_STEREO
#define UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output)
#define UNITY_TRANSFER_VERTEX_OUTPUT_STEREO(input, output)
#define UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX(input)

#endif // UNITY_INSTANCING_INCLUDED
