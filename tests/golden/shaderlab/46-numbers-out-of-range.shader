// Numbers that do not fit what they set: each is a located error, never a
// cast of an out-of-range double to int (undefined behaviour).
Shader "Tests/Errors/Numbers Out Of Range"
{
    Category
    {
        LOD 1e23
        SubShader
        {
            LOD -5
            Pass
            {
                Stencil { Ref 1e23 }
            }
        }
        SubShader
        {
            LOD 1.5
            Pass
            {
                Stencil { Ref 3000000000 ReadMask 255 }
            }
        }
    }
}
