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
    @location(1) p: vec4<f32>,
    @location(2) q: vec4<f32>,
    @location(3) color: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, inst: Instance) -> VsOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0));
    let k = corners[vi];
    let pad = 2.0 / cam.px_per_m;
    var lo: vec2<f32>;
    var hi: vec2<f32>;
    let kind = inst.q.x;
    if (kind < 0.5) {
        let r = inst.q.y + pad;
        lo = inst.p.xy - vec2<f32>(r, r);
        hi = inst.p.xy + vec2<f32>(r, r);
    } else if (kind < 1.5) {
        let r = inst.q.y + pad;
        lo = min(inst.p.xy, inst.p.zw) - vec2<f32>(r, r);
        hi = max(inst.p.xy, inst.p.zw) + vec2<f32>(r, r);
    } else {
        let r = length(inst.p.zw) + pad;
        lo = inst.p.xy - vec2<f32>(r, r);
        hi = inst.p.xy + vec2<f32>(r, r);
    }
    let world = mix(lo, hi, k * 0.5 + vec2<f32>(0.5, 0.5));
    var out: VsOut;
    out.pos = vec4<f32>((world - cam.center) * cam.to_clip, 0.0, 1.0);
    out.world = world;
    out.p = inst.p;
    out.q = inst.q;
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
        let c = cos(in.q.z);
        let s = sin(in.q.z);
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
