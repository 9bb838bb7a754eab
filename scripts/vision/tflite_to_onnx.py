"""Convert MediaPipe's TFLite models to ONNX (opset 13), without TensorFlow.

Reads the flatbuffer with the `tflite` package and writes an ONNX graph with `onnx`. Covers exactly the ops of
the models manikin ships (pose landmark, pose detector, hand landmark, face mesh); anything else is refused by
name. Every 4-D activation is kept NCHW inside the graph: one Transpose after the NHWC input, one before a
RESHAPE/FULLY_CONNECTED (so flattening follows TFLite's NHWC order). 4-D outputs stay NCHW (documented in the
crate). fp16 weights behind DEQUANTIZE and CSR-sparse weights behind DENSIFY become fp32 initializers.

    python tflite_to_onnx.py model.tflite model.onnx
"""

import sys

import numpy as np
import onnx
import tflite
from onnx import TensorProto, helper, numpy_helper

OPS = {v: k for k, v in tflite.BuiltinOperator.__dict__.items() if not k.startswith("_")}
NP_TYPES = {tflite.TensorType.FLOAT32: np.float32, tflite.TensorType.FLOAT16: np.float16,
            tflite.TensorType.INT32: np.int32, tflite.TensorType.INT64: np.int64}
NCHW = (0, 3, 1, 2)
NHWC = (0, 2, 3, 1)


def options(op, cls):
    o = cls()
    table = op.BuiltinOptions()
    o.Init(table.Bytes, table.Pos)
    return o


class Converter:
    def __init__(self, path):
        self.buf = open(path, "rb").read()
        self.model = tflite.Model.GetRootAsModel(self.buf, 0)
        self.graph = self.model.Subgraphs(0)
        self.nodes, self.inits = [], []
        self.consts = {}  # tflite tensor index -> numpy array (weights, shapes)
        self.names = {}  # tflite tensor index -> ONNX value name (NCHW for 4-D activations)
        self.count = 0

    # --- tensors -------------------------------------------------------------------------------------------
    def tensor(self, i):
        return self.graph.Tensors(i)

    def shape(self, i):
        t = self.tensor(i)
        return [int(v) for v in t.ShapeAsNumpy()] if t.ShapeLength() else []

    def raw(self, i):
        t = self.tensor(i)
        b = self.model.Buffers(t.Buffer())
        if b is None or b.DataLength() == 0:
            return None
        data = np.frombuffer(b.DataAsNumpy().tobytes(), dtype=NP_TYPES[t.Type()])
        return data

    def const(self, i):
        if i in self.consts:
            return self.consts[i]
        data = self.raw(i)
        if data is None:
            return None
        if self.tensor(i).Sparsity() is None:
            data = data.reshape(self.shape(i))
        self.consts[i] = data
        return data

    def fresh(self, hint):
        self.count += 1
        return f"{hint}_{self.count}"

    def init(self, array, hint):
        name = self.fresh(hint)
        self.inits.append(numpy_helper.from_array(np.ascontiguousarray(array), name))
        return name

    def node(self, op, inputs, hint, **attrs):
        out = self.fresh(hint)
        self.nodes.append(helper.make_node(op, inputs, [out], **attrs))
        return out

    def value(self, i):
        """The ONNX name of an activation or a constant (constants in their TFLite layout)."""
        if i in self.names:
            return self.names[i]
        c = self.const(i)
        if c is None:
            raise ValueError(f"tensor {i} ({self.tensor(i).Name()}) has no producer")
        name = self.init(c.astype(np.float32) if c.dtype == np.float16 else c, "const")
        self.names[i] = name
        return name

    # --- helpers -------------------------------------------------------------------------------------------
    def activation(self, x, fused):
        if fused == tflite.ActivationFunctionType.NONE:
            return x
        if fused == tflite.ActivationFunctionType.RELU:
            return self.node("Relu", [x], "relu")
        if fused == tflite.ActivationFunctionType.RELU6:
            lo = self.init(np.array(0.0, np.float32), "zero")
            hi = self.init(np.array(6.0, np.float32), "six")
            return self.node("Clip", [x, lo, hi], "relu6")
        raise ValueError(f"fused activation {fused} is not supported")

    @staticmethod
    def same_pads(size, kernel, stride, dilation=1):
        out = -(-size // stride)
        total = max((out - 1) * stride + (kernel - 1) * dilation + 1 - size, 0)
        return total // 2, total - total // 2

    def spatial_pads(self, padding, in_shape, kh, kw, sh, sw, dh=1, dw=1):
        if padding == tflite.Padding.VALID:
            return [0, 0, 0, 0]
        top, bottom = self.same_pads(in_shape[1], kh, sh, dh)
        left, right = self.same_pads(in_shape[2], kw, sw, dw)
        return [top, left, bottom, right]

    def to_nhwc(self, x):
        return self.node("Transpose", [x], "nhwc", perm=list(NHWC))

    # --- ops -----------------------------------------------------------------------------------------------
    def convert(self, op, name, ins, outs):
        sh = lambda i: self.shape(i)  # noqa: E731
        out = outs[0]
        if name == "DEQUANTIZE" or name == "DENSIFY":
            src = self.const(ins[0])
            if name == "DENSIFY":
                src = self.densify(ins[0])
            self.consts[out] = src.astype(np.float32).reshape(sh(out))
            return None
        if name == "CONV_2D":
            o = options(op, tflite.Conv2DOptions)
            w = self.const(ins[1]).transpose(0, 3, 1, 2)  # OHWI -> OIHW
            k = [w.shape[2], w.shape[3]]
            pads = self.spatial_pads(o.Padding(), sh(ins[0]), *k, o.StrideH(), o.StrideW(),
                                     o.DilationHFactor(), o.DilationWFactor())
            args = [self.value(ins[0]), self.init(w, "w")]
            if len(ins) > 2 and ins[2] >= 0:
                args.append(self.init(self.const(ins[2]), "b"))
            y = self.node("Conv", args, "conv", kernel_shape=k, strides=[o.StrideH(), o.StrideW()],
                          dilations=[o.DilationHFactor(), o.DilationWFactor()], pads=pads)
            return self.activation(y, o.FusedActivationFunction())
        if name == "DEPTHWISE_CONV_2D":
            o = options(op, tflite.DepthwiseConv2DOptions)
            w = self.const(ins[1])  # 1, KH, KW, C*M
            c_in = sh(ins[0])[3]
            w = w.transpose(3, 0, 1, 2)  # C*M, 1, KH, KW
            k = [w.shape[2], w.shape[3]]
            pads = self.spatial_pads(o.Padding(), sh(ins[0]), *k, o.StrideH(), o.StrideW(),
                                     o.DilationHFactor(), o.DilationWFactor())
            args = [self.value(ins[0]), self.init(w, "w")]
            if len(ins) > 2 and ins[2] >= 0:
                args.append(self.init(self.const(ins[2]), "b"))
            y = self.node("Conv", args, "dwconv", kernel_shape=k, strides=[o.StrideH(), o.StrideW()],
                          dilations=[o.DilationHFactor(), o.DilationWFactor()], pads=pads, group=c_in)
            return self.activation(y, o.FusedActivationFunction())
        if name in ("ADD", "MUL"):
            o = options(op, tflite.AddOptions if name == "ADD" else tflite.MulOptions)
            a, b = (self.nchw_operand(i, len(sh(out))) for i in ins)
            y = self.node("Add" if name == "ADD" else "Mul", [a, b], name.lower())
            return self.activation(y, o.FusedActivationFunction())
        if name == "PAD":
            p = self.const(ins[1]).astype(np.int64)  # [rank, 2], NHWC
            if len(sh(ins[0])) == 4:
                p = p[list(NCHW)]
            pads = self.init(np.concatenate([p[:, 0], p[:, 1]]), "pads")
            return self.node("Pad", [self.value(ins[0]), pads], "pad", mode="constant")
        if name in ("MAX_POOL_2D", "AVERAGE_POOL_2D"):
            o = options(op, tflite.Pool2DOptions)
            k = [o.FilterHeight(), o.FilterWidth()]
            pads = self.spatial_pads(o.Padding(), sh(ins[0]), *k, o.StrideH(), o.StrideW())
            kind = "MaxPool" if name == "MAX_POOL_2D" else "AveragePool"
            extra = {} if kind == "MaxPool" else {"count_include_pad": 0}
            y = self.node(kind, [self.value(ins[0])], kind.lower(), kernel_shape=k,
                          strides=[o.StrideH(), o.StrideW()], pads=pads, **extra)
            return self.activation(y, o.FusedActivationFunction())
        if name == "RESIZE_BILINEAR":
            o = options(op, tflite.ResizeBilinearOptions)
            n, _, _, c = sh(ins[0])
            h, w = (int(v) for v in self.const(ins[1]))
            mode = "half_pixel" if o.HalfPixelCenters() else ("align_corners" if o.AlignCorners() else "asymmetric")
            sizes = self.init(np.array([n, c, h, w], np.int64), "sizes")
            roi = self.init(np.zeros(0, np.float32), "roi")
            scales = self.init(np.zeros(0, np.float32), "scales")
            return self.node("Resize", [self.value(ins[0]), roi, scales, sizes], "resize", mode="linear",
                             coordinate_transformation_mode=mode)
        if name == "LOGISTIC":
            return self.node("Sigmoid", [self.value(ins[0])], "sigmoid")
        if name == "PRELU":
            slope = self.const(ins[1]).astype(np.float32)  # 1,1,C or C
            slope = slope.reshape(-1)[:, None, None]
            return self.node("PRelu", [self.value(ins[0]), self.init(slope, "slope")], "prelu")
        if name == "RESHAPE":
            x = self.value(ins[0])
            if len(sh(ins[0])) == 4:
                x = self.to_nhwc(x)
            target = self.init(np.array(sh(out), np.int64), "shape")
            y = self.node("Reshape", [x, target], "reshape")
            return self.node("Transpose", [y], "nchw", perm=list(NCHW)) if len(sh(out)) == 4 else y
        if name == "CONCATENATION":
            o = options(op, tflite.ConcatenationOptions)
            rank = len(sh(out))
            axis = o.Axis() % rank
            if rank == 4:
                axis = NCHW.index(axis)
            y = self.node("Concat", [self.value(i) for i in ins], "concat", axis=axis)
            return self.activation(y, o.FusedActivationFunction())
        if name == "DEPTH_TO_SPACE":
            o = options(op, tflite.DepthToSpaceOptions)
            return self.node("DepthToSpace", [self.value(ins[0])], "d2s", blocksize=o.BlockSize(), mode="DCR")
        if name == "MEAN":
            axes = [int(a) % len(sh(ins[0])) for a in np.atleast_1d(self.const(ins[1]))]
            keep = options(op, tflite.ReducerOptions).KeepDims()
            if len(sh(ins[0])) == 4:
                axes = [NCHW.index(a) for a in axes]
            y = self.node("ReduceMean", [self.value(ins[0])], "mean", axes=axes, keepdims=int(keep))
            if len(sh(ins[0])) == 4 and keep:
                return y  # still NCHW
            if len(sh(ins[0])) == 4 and sorted(axes) != [2, 3]:
                raise ValueError("MEAN over channels is not supported")
            return y  # [N, C]: the same in both layouts
        if name == "FULLY_CONNECTED":
            o = options(op, tflite.FullyConnectedOptions)
            x = self.value(ins[0])
            if len(sh(ins[0])) == 4:
                x = self.to_nhwc(x)
            w = self.const(ins[1]).astype(np.float32)  # [out, in]
            x = self.node("Reshape", [x, self.init(np.array([-1, w.shape[1]], np.int64), "shape")], "flat")
            args = [x, self.init(w, "w")]
            if len(ins) > 2 and ins[2] >= 0:
                args.append(self.init(self.const(ins[2]).astype(np.float32), "b"))
            y = self.node("Gemm", args, "fc", transB=1)
            return self.activation(y, o.FusedActivationFunction())
        raise ValueError(f"TFLite op {name} is not supported by this converter")

    def nchw_operand(self, i, rank):
        """An elementwise operand: constants broadcast over NHWC are moved to NCHW."""
        if i in self.names or self.const(i) is None:
            return self.value(i)
        c = self.const(i).astype(np.float32)
        if rank == 4:
            c = c.reshape([1] * (4 - c.ndim) + list(c.shape)).transpose(NCHW)
        return self.init(c, "operand")

    def densify(self, i):
        t = self.tensor(i)
        s = t.Sparsity()
        shape = self.shape(i)
        order = list(s.TraversalOrderAsNumpy())
        if order != list(range(len(shape))) or s.BlockMapLength():
            raise ValueError("only unblocked, row-major sparsity is supported")
        *dense, last = [s.DimMetadata(d) for d in range(s.DimMetadataLength())]
        if any(d.Format() != tflite.DimensionType.DENSE for d in dense) or last.Format() != tflite.DimensionType.SPARSE_CSR:
            raise ValueError("only dense dimensions followed by one CSR dimension are supported")
        vec = {1: tflite.Int32Vector, 2: tflite.Uint16Vector, 3: tflite.Uint8Vector}

        def read(kind, table):
            v = vec[kind]()
            v.Init(table.Bytes, table.Pos)
            return v.ValuesAsNumpy().astype(np.int64)

        segments = read(last.ArraySegmentsType(), last.ArraySegments())
        indices = read(last.ArrayIndicesType(), last.ArrayIndices())
        values = self.raw(i)
        rows = int(np.prod(shape[:-1]))
        if len(segments) != rows + 1 or len(indices) != len(values):
            raise ValueError("inconsistent sparsity metadata")
        out = np.zeros((rows, shape[-1]), values.dtype)
        for r in range(rows):
            a, b = segments[r], segments[r + 1]
            out[r, indices[a:b]] = values[a:b]
        return out.reshape(shape)

    # --- graph ---------------------------------------------------------------------------------------------
    def run(self):
        g = self.graph
        inputs, outputs = [], []
        for k in range(g.InputsLength()):
            i = g.Inputs(k)
            name = self.tensor(i).Name().decode()
            inputs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, self.shape(i)))
            self.names[i] = self.node("Transpose", [name], "nchw", perm=list(NCHW)) if len(self.shape(i)) == 4 else name
        for k in range(g.OperatorsLength()):
            op = g.Operators(k)
            code = self.model.OperatorCodes(op.OpcodeIndex())
            name = OPS[max(code.BuiltinCode(), code.DeprecatedBuiltinCode())]
            ins = [op.Inputs(j) for j in range(op.InputsLength())]
            outs = [op.Outputs(j) for j in range(op.OutputsLength())]
            y = self.convert(op, name, ins, outs)
            if y is not None:
                self.names[outs[0]] = y
        for k in range(g.OutputsLength()):
            i = g.Outputs(k)
            name = self.tensor(i).Name().decode()
            s = self.shape(i)
            s = [s[j] for j in NCHW] if len(s) == 4 else s
            self.nodes.append(helper.make_node("Identity", [self.names[i]], [name]))
            outputs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, s))
        graph = helper.make_graph(self.nodes, "mediapipe", inputs, outputs, self.inits)
        model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)],
                                  producer_name="manikin tflite_to_onnx")
        model.ir_version = 8
        onnx.checker.check_model(model)
        return model


def main():
    src, dst = sys.argv[1], sys.argv[2]
    model = Converter(src).run()
    onnx.save(model, dst)
    print(f"{src} -> {dst}: {len(model.graph.node)} nodes, {len(model.graph.initializer)} initializers")


if __name__ == "__main__":
    main()
