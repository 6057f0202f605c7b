// The attributes of fires_included.vert, in a header it includes: the finding is placed here.
layout (location = 0) in vec3 aPos;
layout (location = 3) in vec3 aNormal; // EXPECT: warning@:31 vertex-input-location "'aNormal' is at location 3, which the cube does not feed (it feeds positions at 0, normals at 1 and texture coordinates at 2), so it reads (0, 0, 0, 1) at every vertex: use layout (location = 1)"
