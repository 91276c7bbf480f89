// The benchmarks' bridge to Embree 3: a soup's triangles as an Embree scene, and cglib's
// rays as Embree's, so that both tracers get the same geometry and the same rays.
#pragma once

#include <cglib/rt/ray.h>
#include <cglib/rt/triangle_soup.h>

#include <embree3/rtcore.h>

#include <cstring>
#include <stdexcept>

/// The soup as one Embree triangle mesh with indices 0, 1, 2, ... (triangle i of the soup is
/// Embree's primitive i), built at Embree's default quality. `device_config` is passed to
/// rtcNewDevice (null: Embree's defaults, "threads=1": one build thread).
struct EmbreeScene {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;

    EmbreeScene(const TriangleSoup& soup, const char* device_config)
    {
        device = rtcNewDevice(device_config);
        if (!device)
            throw std::runtime_error("rtcNewDevice failed");
        scene = rtcNewScene(device);
        RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), soup.vertices.size()));
        static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "vertices are copied as packed floats");
        std::memcpy(vertices, soup.vertices.data(), soup.vertices.size() * sizeof(glm::vec3));
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), soup.num_triangles()));
        for (size_t i = 0; i < soup.vertices.size(); ++i)
            indices[i] = static_cast<unsigned>(i);
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene, geometry);
        rtcReleaseGeometry(geometry);
        rtcCommitScene(scene);
    }
    ~EmbreeScene()
    {
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    }
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;
};

/// `ray` for rtcOccluded1: the same origin, direction and [tmin, tmax].
inline RTCRay embree_ray(const Ray& ray)
{
    RTCRay r {};
    r.org_x = ray.origin.x;
    r.org_y = ray.origin.y;
    r.org_z = ray.origin.z;
    r.dir_x = ray.direction.x;
    r.dir_y = ray.direction.y;
    r.dir_z = ray.direction.z;
    r.tnear = ray.tmin;
    r.tfar = ray.tmax;
    r.mask = ~0u;
    return r;
}

/// `ray` for rtcIntersect1, with no hit yet.
inline RTCRayHit embree_ray_hit(const Ray& ray)
{
    RTCRayHit rh {};
    rh.ray = embree_ray(ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

/// True if rtcOccluded1 found `ray` blocked (Embree then sets tfar to -inf).
inline bool embree_occluded(const RTCRay& ray)
{
    return ray.tfar < 0.0f;
}
