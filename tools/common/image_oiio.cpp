// image_oiio.cpp: the image module, liblitgl-image.so: tools/common/image.h
// over OpenImageIO's ImageBuf and ImageBufAlgo.  All pixel work (flips,
// channel selection, comparison, differences, encoding) is OIIO's; this
// file only adapts types and turns errors and exceptions into tc_err
// messages.  image.c loads it the first time a tool reads, writes or
// compares an image, and reaches it through the one table it exports.
#include "image_module.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

namespace {

using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::TypeDesc;
namespace IBA = OIIO::ImageBufAlgo;

// Signals a failure already described in a message; caught at the C edge.
struct failure {
    std::string msg;
};

[[noreturn]] void fail(const std::string &msg)
{
    throw failure{msg};
}

void check_image(const tc_image *img, const char *what)
{
    if (!img || !img->pixels || img->width <= 0 || img->height <= 0 ||
        (img->channels != 3 && img->channels != 4))
        fail(std::string(what) + ": not a valid 8-bit RGB or RGBA image");
}

// The number of channels to use: 0 means all of img's.
int pick_channels(const tc_image *img, int channels)
{
    if (channels == 0)
        return img->channels;
    if (channels < 1 || channels > img->channels)
        fail("cannot use " + std::to_string(channels) + " channels of a " +
             std::to_string(img->channels) + "-channel image");
    return channels;
}

// An upright ImageBuf of img's first nch channels.  It may wrap img's
// memory (read-only use), so it must not outlive img.
ImageBuf upright(const tc_image *img, int nch)
{
    ImageSpec spec(img->width, img->height, img->channels, TypeDesc::UINT8);
    ImageBuf buf(spec, const_cast<unsigned char *>(img->pixels));
    if (img->bottom_up) {
        buf = IBA::flip(buf);
        if (buf.has_error())
            fail("flip: " + buf.geterror());
    }
    if (nch != img->channels) {
        buf = IBA::channels(buf, nch, {});
        if (buf.has_error())
            fail("channel selection: " + buf.geterror());
    }
    return buf;
}

void write_buf(const ImageBuf &buf, const char *path)
{
    if (!path || !*path)
        fail("no output file name");
    if (!buf.write(path, TypeDesc::UINT8)) {
        std::string why = buf.geterror() + OIIO::geterror();
        fail(std::string("cannot write ") + path + ": " +
             (why.empty() ? std::string("no writer for this file name's "
                                        "extension (use .png)")
                          : why));
    }
}

void set_err(tc_err *err, const std::string &msg)
{
    if (err)
        std::snprintf(err->msg, sizeof err->msg, "%s", msg.c_str());
}

// Run body, mapping every exception to -1 and a message.
template <class F> int guarded(tc_err *err, F body)
{
    try {
        body();
        return 0;
    } catch (const failure &f) {
        set_err(err, f.msg);
    } catch (const std::exception &e) {
        set_err(err, std::string("image error: ") + e.what());
    } catch (...) {
        set_err(err, "image error: unknown exception");
    }
    return -1;
}

// IBA::compare counts, per pixel, those with some channel more than
// fail_levels apart (nfail) and more than warn_levels apart (nwarn, which
// includes the failures), with the mean and maximum.  OIIO compares in
// [0,1], so a threshold sits half a level above the integer it stands
// for.  In OIIO 2.4 CompareResults::error is set whenever nfail > 0, so
// it signals a real error only with no failures counted.
OIIO::ImageBufAlgo::CompareResults compare_above(const ImageBuf &a,
                                                 const ImageBuf &b,
                                                 double fail_levels,
                                                 double warn_levels)
{
    auto r = IBA::compare(a, b, float((fail_levels + 0.5) / 255.0),
                          float((warn_levels + 0.5) / 255.0));
    if ((r.error && r.nfail == 0) || a.has_error() || b.has_error()) {
        std::string why = a.geterror() + b.geterror() + OIIO::geterror();
        fail("compare: " + (why.empty() ? std::string("failed") : why));
    }
    return r;
}

int oiio_write(const char *path, const tc_image *img,
               int write_channels, tc_err *err)
{
    return guarded(err, [&] {
        check_image(img, path ? path : "image");
        int nch = pick_channels(img, write_channels);
        write_buf(upright(img, nch), path);
    });
}

int oiio_read_rgba8(const char *path, tc_image *out, tc_err *err)
{
    if (out)
        std::memset(out, 0, sizeof *out);
    return guarded(err, [&] {
        if (!out || !path)
            fail("tc_image_read_rgba8: null argument");
        ImageBuf in(path);
        if (!in.read(0, 0, true, TypeDesc::UINT8))
            fail(std::string("cannot read ") + path + ": " + in.geterror());
        int nch = in.nchannels();
        // Grey (+alpha) to RGBA, RGB gets an opaque alpha.
        int order[4] = {0, 1, 2, 3};
        float fill[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        if (nch <= 2) {
            order[1] = order[2] = 0;
            order[3] = nch == 2 ? 1 : -1;
        } else if (nch == 3) {
            order[3] = -1;
        }
        ImageBuf rgba = IBA::channels(in, 4, order, fill);
        if (rgba.has_error())
            fail(std::string("cannot convert ") + path + ": " + rgba.geterror());
        const ImageSpec &spec = rgba.spec();
        size_t bytes = size_t(spec.width) * size_t(spec.height) * 4;
        auto *pixels = static_cast<unsigned char *>(std::malloc(bytes ? bytes : 1));
        if (!pixels)
            fail(std::string("out of memory reading ") + path);
        if (!rgba.get_pixels(rgba.roi(), TypeDesc::UINT8, pixels)) {
            std::free(pixels);
            fail(std::string("cannot read pixels of ") + path + ": " +
                 rgba.geterror());
        }
        out->width = spec.width;
        out->height = spec.height;
        out->channels = 4;
        out->bottom_up = false;
        out->pixels = pixels;
    });
}

int oiio_compare(const tc_image *a, const tc_image *b,
                 int channels, tc_image_stats *out, tc_err *err)
{
    return guarded(err, [&] {
        check_image(a, "first image");
        check_image(b, "second image");
        if (!out)
            fail("tc_image_compare: null result");
        if (a->width != b->width || a->height != b->height)
            fail("image sizes differ: " + std::to_string(a->width) + "x" +
                 std::to_string(a->height) + " vs " + std::to_string(b->width) +
                 "x" + std::to_string(b->height));
        int nch = pick_channels(a, channels);
        pick_channels(b, nch);
        ImageBuf ua = upright(a, nch), ub = upright(b, nch);
        auto one = compare_above(ua, ub, 1.0, 0.0);
        auto two = compare_above(ua, ub, 2.0, 2.0);
        std::memset(out, 0, sizeof *out);
        out->max_diff = int(one.maxerror * 255.0 + 0.5);
        out->mean_diff = one.meanerror * 255.0;
        out->pixels = size_t(a->width) * size_t(a->height);
        out->differing = size_t(one.nwarn);
        out->beyond_one = size_t(one.nfail);
        out->beyond_two = size_t(two.nfail);
        out->max_x = one.maxx;
        out->max_y = one.maxy;
    });
}

int oiio_write_diff(const char *path, const tc_image *a,
                    const tc_image *b, int channels, float gain,
                    tc_err *err)
{
    return guarded(err, [&] {
        check_image(a, "first image");
        check_image(b, "second image");
        if (a->width != b->width || a->height != b->height)
            fail("image sizes differ");
        int nch = pick_channels(a, channels);
        pick_channels(b, nch);
        ImageBuf diff = IBA::absdiff(upright(a, nch), upright(b, nch));
        if (diff.has_error())
            fail("absdiff: " + diff.geterror());
        ImageBuf amplified = IBA::mul(diff, gain);
        if (amplified.has_error())
            fail("scaling the difference: " + amplified.geterror());
        write_buf(amplified, path);
    });
}

} // namespace

// The module's one exported symbol (the rest is hidden).
extern "C" __attribute__((visibility("default"))) const tc_image_ops TC_IMAGE_OPS = {
    TC_IMAGE_OPS_VERSION, oiio_write, oiio_read_rgba8, oiio_compare, oiio_write_diff,
};
