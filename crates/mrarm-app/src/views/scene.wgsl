// Signed-distance shapes in world metres, one instance each, antialiased over one pixel.
struct Camera {
    center: vec2<f32>,   // world point at the middle of the view [m]
    to_clip: vec2<f32>,  // clip units per metre (x, y)
    px_per_m: f32,       // physical pixels per metre
    pad0: f32,
    pad1: f32,
    pad2: f32,
};
@group(0) @binding(0) var<uniform> cam: Camera;

struct Instance {
    @location(0) p: vec4<f32>,     // circle: c, -, -; segment: a, b; box: c, h
    @location(1) q: vec4<f32>,     // kind (0 circle, 1 segment, 2 box), radius or half-width, angle, -
    @location(2) color: vec4<f32>,
};

struct VsOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) world: vec2<f32>,
    // the same for the whole quad: not interpolated
    @location(1) @interpolate(flat) p: vec4<f32>,
    @location(2) @interpolate(flat) q: vec4<f32>,  // kind, radius or half-width, a box's cos and sin
    @location(3) @interpolate(flat) color: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, inst: Instance) -> VsOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0));
    let k = corners[vi];
    // each shape's quad hugs it, turned with it (a box's, a segment's), so that no pixel outside
    // a shape and its antialiasing margin of two pixels runs the fragment shader
    let pad = 2.0 / cam.px_per_m;
    var centre: vec2<f32>;
    var axis = vec2<f32>(1.0, 0.0);
    var half: vec2<f32>;
    let kind = inst.q.x;
    if (kind < 0.5) {
        centre = inst.p.xy;
        half = vec2<f32>(inst.q.y + pad, inst.q.y + pad);
    } else if (kind < 1.5) {
        let ba = inst.p.zw - inst.p.xy;
        let len = length(ba);
        if (len > 1e-9) {
            axis = ba / len;
        }
        centre = 0.5 * (inst.p.xy + inst.p.zw);
        half = vec2<f32>(0.5 * len + inst.q.y + pad, inst.q.y + pad);
    } else {
        centre = inst.p.xy;
        axis = vec2<f32>(cos(inst.q.z), sin(inst.q.z));
        half = inst.p.zw + vec2<f32>(pad, pad);
    }
    let normal = vec2<f32>(-axis.y, axis.x);
    let world = centre + axis * (k.x * half.x) + normal * (k.y * half.y);
    var out: VsOut;
    out.pos = vec4<f32>((world - cam.center) * cam.to_clip, 0.0, 1.0);
    out.world = world;
    out.p = inst.p;
    // a box's turn as its cosine and sine, taken once here rather than in every fragment
    out.q = vec4<f32>(inst.q.x, inst.q.y, axis.x, axis.y);
    out.color = inst.color;
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let kind = in.q.x;
    var d: f32;
    if (kind < 0.5) {
        d = length(in.world - in.p.xy) - in.q.y;
    } else if (kind < 1.5) {
        let a = in.p.xy;
        let ba = in.p.zw - a;
        let pa = in.world - a;
        let h = clamp(dot(pa, ba) / max(dot(ba, ba), 1e-12), 0.0, 1.0);
        d = length(pa - ba * h) - in.q.y;
    } else {
        let c = in.q.z;
        let s = in.q.w;
        let rel = in.world - in.p.xy;
        let local = vec2<f32>(c * rel.x + s * rel.y, -s * rel.x + c * rel.y);
        let e = abs(local) - in.p.zw;
        d = length(max(e, vec2<f32>(0.0, 0.0))) + min(max(e.x, e.y), 0.0);
    }
    let alpha = clamp(0.5 - d * cam.px_per_m, 0.0, 1.0) * in.color.a;
    if (alpha <= 0.002) {
        discard;
    }
    return vec4<f32>(in.color.rgb * alpha, alpha);
}
