//! The scene's custom wgpu pipeline: one instanced quad per primitive, shaded by its signed
//! distance (`scene.wgsl`), drawn inside egui through a paint callback. The pipeline is created
//! once and kept in the renderer's callback resources.

use crate::live::scene::Prim;
use eframe::egui_wgpu::wgpu::util::DeviceExt;
use eframe::egui_wgpu::{self, wgpu};

/// One primitive as the shader reads it.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Instance {
    p: [f32; 4],
    q: [f32; 4],
    color: [f32; 4],
}

impl From<&Prim> for Instance {
    fn from(p: &Prim) -> Instance {
        match *p {
            Prim::Circle { c, r, color } => Instance {
                p: [c[0], c[1], 0.0, 0.0],
                q: [0.0, r, 0.0, 0.0],
                color,
            },
            Prim::Segment { a, b, w, color } => Instance {
                p: [a[0], a[1], b[0], b[1]],
                q: [1.0, w, 0.0, 0.0],
                color,
            },
            Prim::Box { c, h, angle, color } => Instance {
                p: [c[0], c[1], h[0], h[1]],
                q: [2.0, 0.0, angle, 0.0],
                color,
            },
        }
    }
}

/// The camera uniform.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Camera {
    /// World point at the view's centre [m].
    pub center: [f32; 2],
    /// Clip units per metre.
    pub to_clip: [f32; 2],
    /// Physical pixels per metre.
    pub px_per_m: f32,
    pad: [f32; 3],
}

impl Camera {
    /// A camera looking at `center` with `px_per_m` physical pixels per metre over a view of
    /// `size_px` physical pixels (the same scale on both axes: correct aspect at any size).
    pub fn new(center: [f32; 2], px_per_m: f32, size_px: [f32; 2]) -> Camera {
        Camera {
            center,
            to_clip: [
                2.0 * px_per_m / size_px[0].max(1.0),
                2.0 * px_per_m / size_px[1].max(1.0),
            ],
            px_per_m,
            pad: [0.0; 3],
        }
    }
}

/// GPU resources of the scene, created once.
pub struct ScenePipeline {
    pipeline: wgpu::RenderPipeline,
    bind_group: wgpu::BindGroup,
    camera: wgpu::Buffer,
    instances: wgpu::Buffer,
    capacity: usize,
    count: u32,
}

impl ScenePipeline {
    /// Creates the pipeline for the egui renderer's target format and registers it.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let device = &render_state.device;
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mrarm scene"),
            source: wgpu::ShaderSource::Wgsl(include_str!("scene.wgsl").into()),
        });
        let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("mrarm camera"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("mrarm scene"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("mrarm scene"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<Instance>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4],
                })],
            },
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: render_state.target_format,
                    blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            multiview_mask: None,
            cache: None,
        });
        let camera = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("mrarm camera"),
            contents: bytemuck::bytes_of(&Camera::new([0.0, 0.0], 100.0, [100.0, 100.0])),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("mrarm camera"),
            layout: &bgl,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: camera.as_entire_binding(),
            }],
        });
        let capacity = 1024;
        let instances = instance_buffer(device, capacity);
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(ScenePipeline {
                pipeline,
                bind_group,
                camera,
                instances,
                capacity,
                count: 0,
            });
    }
}

fn instance_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("mrarm instances"),
        size: (capacity * std::mem::size_of::<Instance>()) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// One frame's scene for the paint callback.
pub struct SceneCallback {
    /// The primitives.
    pub instances: Vec<Instance>,
    /// The camera.
    pub camera: Camera,
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(res) = resources.get_mut::<ScenePipeline>() {
            if self.instances.len() > res.capacity {
                res.capacity = self.instances.len().next_power_of_two();
                res.instances = instance_buffer(device, res.capacity);
            }
            queue.write_buffer(&res.instances, 0, bytemuck::cast_slice(&self.instances));
            queue.write_buffer(&res.camera, 0, bytemuck::bytes_of(&self.camera));
            res.count = self.instances.len() as u32;
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: eframe::egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(res) = resources.get::<ScenePipeline>() {
            pass.set_pipeline(&res.pipeline);
            pass.set_bind_group(0, &res.bind_group, &[]);
            pass.set_vertex_buffer(0, res.instances.slice(..));
            pass.draw(0..6, 0..res.count);
        }
    }
}
