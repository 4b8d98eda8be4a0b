<?xml version="1.0"?>
<net name="onnx_Frontend_IR" version="11">
	<layers>
		<layer id="0" name="left" type="Parameter" version="opset1">
			<data shape="?,3,?,?" element_type="f32" />
			<output>
				<port id="0" precision="FP32" names="left">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1" name="right" type="Parameter" version="opset1">
			<data shape="?,3,?,?" element_type="f32" />
			<output>
				<port id="0" precision="FP32" names="right">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2" name="/normalize/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="0" size="4" />
			<output>
				<port id="0" precision="FP32" names="/normalize/Constant_output_0" />
			</output>
		</layer>
		<layer id="3" name="/normalize/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/normalize/Div_output_0">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="4" name="/normalize/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="1, 3, 1, 1" offset="4" size="12" />
			<output>
				<port id="0" precision="FP32" names="/normalize/Constant_1_output_0">
					<dim>1</dim>
					<dim>3</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="5" name="/normalize/Sub" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>3</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/normalize/Sub_output_0">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="6" name="/normalize/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="1, 3, 1, 1" offset="16" size="12" />
			<output>
				<port id="0" precision="FP32" names="/normalize/Constant_2_output_0">
					<dim>1</dim>
					<dim>3</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="7" name="/normalize/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>3</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/normalize/Mul_output_0">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="8" name="/normalize_1/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="0" size="4" />
			<output>
				<port id="0" precision="FP32" names="/normalize_1/Constant_output_0" />
			</output>
		</layer>
		<layer id="9" name="/normalize_1/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/normalize_1/Div_output_0">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="10" name="/normalize_1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="1, 3, 1, 1" offset="4" size="12" />
			<output>
				<port id="0" precision="FP32" names="/normalize_1/Constant_1_output_0">
					<dim>1</dim>
					<dim>3</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="11" name="/normalize_1/Sub" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>3</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/normalize_1/Sub_output_0">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="12" name="/normalize_1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="1, 3, 1, 1" offset="16" size="12" />
			<output>
				<port id="0" precision="FP32" names="/normalize_1/Constant_2_output_0">
					<dim>1</dim>
					<dim>3</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="13" name="/normalize_1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>3</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/normalize_1/Mul_output_0">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="14" name="/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_output_0">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="15" name="onnx::Conv_1698" type="Const" version="opset1">
			<data element_type="f32" shape="8, 3, 3, 3" offset="28" size="864" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1698">
					<dim>8</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="16" name="/features/stem/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>3</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>8</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="17" name="onnx::Conv_1699" type="Const" version="opset1">
			<data element_type="f32" shape="8" offset="892" size="32" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1699">
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="18" name="Constant_11001" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="19" name="ShapeOf_11007" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="20" name="ShapeOf_10999" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="21" name="ShapeOf_11000" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="22" name="Constant_11002" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="23" name="Subtract_11003" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="24" name="Broadcast_11004" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="25" name="Concat_11008" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="26" name="Reshape_11009" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="27" name="/features/stem/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/stem/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="28" name="/features/stem/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/stem/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="29" name="onnx::Conv_1701" type="Const" version="opset1">
			<data element_type="f32" shape="8, 8, 3, 3" offset="944" size="2304" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1701">
					<dim>8</dim>
					<dim>8</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="30" name="/features/unet/bottom.0/bottom.0.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>8</dim>
					<dim>8</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="31" name="onnx::Conv_1702" type="Const" version="opset1">
			<data element_type="f32" shape="8" offset="3248" size="32" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1702">
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="32" name="Constant_11017" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="33" name="ShapeOf_11023" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="34" name="ShapeOf_11015" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="35" name="ShapeOf_11016" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="36" name="Constant_11018" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="37" name="Subtract_11019" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="38" name="Broadcast_11020" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="39" name="Concat_11024" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="40" name="Reshape_11025" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="41" name="/features/unet/bottom.0/bottom.0.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/bottom.0/bottom.0.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="42" name="/features/unet/bottom.0/bottom.0.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/bottom.0/bottom.0.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="43" name="onnx::Conv_1704" type="Const" version="opset1">
			<data element_type="f32" shape="8, 8, 3, 3" offset="3280" size="2304" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1704">
					<dim>8</dim>
					<dim>8</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="44" name="/features/unet/bottom.0/bottom.0.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>8</dim>
					<dim>8</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="45" name="onnx::Conv_1705" type="Const" version="opset1">
			<data element_type="f32" shape="8" offset="5584" size="32" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1705">
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="46" name="Constant_11033" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="47" name="ShapeOf_11039" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="48" name="ShapeOf_11031" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="49" name="ShapeOf_11032" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="50" name="Constant_11034" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="51" name="Subtract_11035" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="52" name="Broadcast_11036" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="53" name="Concat_11040" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="54" name="Reshape_11041" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="55" name="/features/unet/bottom.0/bottom.0.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/bottom.0/bottom.0.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="56" name="/features/unet/bottom.0/bottom.0.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/bottom.0/bottom.0.0/Add_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="57" name="/features/unet/bottom.0/bottom.0.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/bottom.0/bottom.0.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="58" name="onnx::Conv_1707" type="Const" version="opset1">
			<data element_type="f32" shape="16, 8, 3, 3" offset="5616" size="4608" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1707">
					<dim>16</dim>
					<dim>8</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="59" name="/features/unet/bottom.1/bottom.1.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>8</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="60" name="onnx::Conv_1708" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="10224" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1708">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="61" name="Constant_11050" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="62" name="ShapeOf_11056" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="63" name="ShapeOf_11048" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="64" name="ShapeOf_11049" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="65" name="Constant_11051" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="66" name="Subtract_11052" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="67" name="Broadcast_11053" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="68" name="Concat_11057" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="69" name="Reshape_11058" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="70" name="/features/unet/bottom.1/bottom.1.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/bottom.1/bottom.1.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="71" name="/features/unet/bottom.1/bottom.1.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/bottom.1/bottom.1.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="72" name="onnx::Conv_1710" type="Const" version="opset1">
			<data element_type="f32" shape="16, 16, 3, 3" offset="10288" size="9216" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1710">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="73" name="/features/unet/bottom.1/bottom.1.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="74" name="onnx::Conv_1711" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="19504" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1711">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="75" name="Constant_11066" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="76" name="ShapeOf_11072" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="77" name="ShapeOf_11064" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="78" name="ShapeOf_11065" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="79" name="Constant_11067" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="80" name="Subtract_11068" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="81" name="Broadcast_11069" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="82" name="Concat_11073" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="83" name="Reshape_11074" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="84" name="/features/unet/bottom.1/bottom.1.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/bottom.1/bottom.1.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="85" name="onnx::Conv_1713" type="Const" version="opset1">
			<data element_type="f32" shape="16, 8, 1, 1" offset="19568" size="512" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1713">
					<dim>16</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="86" name="/features/unet/bottom.1/bottom.1.0/shortcut/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="87" name="onnx::Conv_1714" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="20080" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1714">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="88" name="Constant_11081" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="89" name="ShapeOf_11087" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="90" name="ShapeOf_11079" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="91" name="ShapeOf_11080" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="92" name="Constant_11082" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="93" name="Subtract_11083" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="94" name="Broadcast_11084" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="95" name="Concat_11088" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="96" name="Reshape_11089" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="97" name="/features/unet/bottom.1/bottom.1.0/shortcut/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/bottom.1/bottom.1.0/shortcut/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="98" name="/features/unet/bottom.1/bottom.1.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/bottom.1/bottom.1.0/Add_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="99" name="/features/unet/bottom.1/bottom.1.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/bottom.1/bottom.1.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="100" name="onnx::Conv_1716" type="Const" version="opset1">
			<data element_type="f32" shape="16, 16, 3, 3" offset="20144" size="9216" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1716">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="101" name="/features/unet/encoder.0/encoder.0.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="102" name="onnx::Conv_1717" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="29360" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1717">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="103" name="Constant_11098" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="104" name="ShapeOf_11104" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="105" name="ShapeOf_11096" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="106" name="ShapeOf_11097" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="107" name="Constant_11099" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="108" name="Subtract_11100" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="109" name="Broadcast_11101" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="110" name="Concat_11105" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="111" name="Reshape_11106" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="112" name="/features/unet/encoder.0/encoder.0.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.0/encoder.0.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="113" name="/features/unet/encoder.0/encoder.0.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/encoder.0/encoder.0.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="114" name="onnx::Conv_1719" type="Const" version="opset1">
			<data element_type="f32" shape="16, 16, 3, 3" offset="29424" size="9216" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1719">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="115" name="/features/unet/encoder.0/encoder.0.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="116" name="onnx::Conv_1720" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="38640" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1720">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="117" name="Constant_11114" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="118" name="ShapeOf_11120" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="119" name="ShapeOf_11112" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="120" name="ShapeOf_11113" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="121" name="Constant_11115" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="122" name="Subtract_11116" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="123" name="Broadcast_11117" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="124" name="Concat_11121" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="125" name="Reshape_11122" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="126" name="/features/unet/encoder.0/encoder.0.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.0/encoder.0.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="127" name="onnx::Conv_1722" type="Const" version="opset1">
			<data element_type="f32" shape="16, 16, 1, 1" offset="38704" size="1024" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1722">
					<dim>16</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="128" name="/features/unet/encoder.0/encoder.0.0/shortcut/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="129" name="onnx::Conv_1723" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="39728" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1723">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="130" name="Constant_11129" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="131" name="ShapeOf_11135" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="132" name="ShapeOf_11127" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="133" name="ShapeOf_11128" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="134" name="Constant_11130" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="135" name="Subtract_11131" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="136" name="Broadcast_11132" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="137" name="Concat_11136" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="138" name="Reshape_11137" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="139" name="/features/unet/encoder.0/encoder.0.0/shortcut/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.0/encoder.0.0/shortcut/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="140" name="/features/unet/encoder.0/encoder.0.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.0/encoder.0.0/Add_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="141" name="/features/unet/encoder.0/encoder.0.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/encoder.0/encoder.0.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="142" name="onnx::Conv_1725" type="Const" version="opset1">
			<data element_type="f32" shape="32, 16, 3, 3" offset="39792" size="18432" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1725">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="143" name="/features/unet/encoder.1/encoder.1.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="144" name="onnx::Conv_1726" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="58224" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1726">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="145" name="Constant_11146" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="146" name="ShapeOf_11152" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="147" name="ShapeOf_11144" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="148" name="ShapeOf_11145" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="149" name="Constant_11147" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="150" name="Subtract_11148" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="151" name="Broadcast_11149" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="152" name="Concat_11153" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="153" name="Reshape_11154" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="154" name="/features/unet/encoder.1/encoder.1.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.1/encoder.1.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="155" name="/features/unet/encoder.1/encoder.1.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/encoder.1/encoder.1.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="156" name="onnx::Conv_1728" type="Const" version="opset1">
			<data element_type="f32" shape="32, 32, 3, 3" offset="58352" size="36864" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1728">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="157" name="/features/unet/encoder.1/encoder.1.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="158" name="onnx::Conv_1729" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="95216" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1729">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="159" name="Constant_11162" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="160" name="ShapeOf_11168" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="161" name="ShapeOf_11160" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="162" name="ShapeOf_11161" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="163" name="Constant_11163" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="164" name="Subtract_11164" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="165" name="Broadcast_11165" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="166" name="Concat_11169" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="167" name="Reshape_11170" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="168" name="/features/unet/encoder.1/encoder.1.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.1/encoder.1.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="169" name="onnx::Conv_1731" type="Const" version="opset1">
			<data element_type="f32" shape="32, 16, 1, 1" offset="95344" size="2048" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1731">
					<dim>32</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="170" name="/features/unet/encoder.1/encoder.1.0/shortcut/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="171" name="onnx::Conv_1732" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="97392" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1732">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="172" name="Constant_11177" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="173" name="ShapeOf_11183" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="174" name="ShapeOf_11175" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="175" name="ShapeOf_11176" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="176" name="Constant_11178" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="177" name="Subtract_11179" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="178" name="Broadcast_11180" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="179" name="Concat_11184" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="180" name="Reshape_11185" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="181" name="/features/unet/encoder.1/encoder.1.0/shortcut/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.1/encoder.1.0/shortcut/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="182" name="/features/unet/encoder.1/encoder.1.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.1/encoder.1.0/Add_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="183" name="/features/unet/encoder.1/encoder.1.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/encoder.1/encoder.1.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="184" name="onnx::Conv_1734" type="Const" version="opset1">
			<data element_type="f32" shape="48, 32, 3, 3" offset="97520" size="55296" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1734">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="185" name="/features/unet/encoder.2/encoder.2.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="186" name="onnx::Conv_1735" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="152816" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1735">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="187" name="Constant_11194" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="188" name="ShapeOf_11200" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="189" name="ShapeOf_11192" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="190" name="ShapeOf_11193" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="191" name="Constant_11195" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="192" name="Subtract_11196" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="193" name="Broadcast_11197" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="194" name="Concat_11201" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="195" name="Reshape_11202" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="196" name="/features/unet/encoder.2/encoder.2.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.2/encoder.2.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="197" name="/features/unet/encoder.2/encoder.2.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/encoder.2/encoder.2.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="198" name="onnx::Conv_1737" type="Const" version="opset1">
			<data element_type="f32" shape="48, 48, 3, 3" offset="153008" size="82944" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1737">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="199" name="/features/unet/encoder.2/encoder.2.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="200" name="onnx::Conv_1738" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="235952" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1738">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="201" name="Constant_11210" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="202" name="ShapeOf_11216" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="203" name="ShapeOf_11208" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="204" name="ShapeOf_11209" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="205" name="Constant_11211" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="206" name="Subtract_11212" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="207" name="Broadcast_11213" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="208" name="Concat_11217" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="209" name="Reshape_11218" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="210" name="/features/unet/encoder.2/encoder.2.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.2/encoder.2.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="211" name="onnx::Conv_1740" type="Const" version="opset1">
			<data element_type="f32" shape="48, 32, 1, 1" offset="236144" size="6144" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1740">
					<dim>48</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="212" name="/features/unet/encoder.2/encoder.2.0/shortcut/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="213" name="onnx::Conv_1741" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="242288" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1741">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="214" name="Constant_11225" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="215" name="ShapeOf_11231" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="216" name="ShapeOf_11223" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="217" name="ShapeOf_11224" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="218" name="Constant_11226" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="219" name="Subtract_11227" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="220" name="Broadcast_11228" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="221" name="Concat_11232" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="222" name="Reshape_11233" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="223" name="/features/unet/encoder.2/encoder.2.0/shortcut/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.2/encoder.2.0/shortcut/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="224" name="/features/unet/encoder.2/encoder.2.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.2/encoder.2.0/Add_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="225" name="/features/unet/encoder.2/encoder.2.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/encoder.2/encoder.2.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="226" name="onnx::Conv_1743" type="Const" version="opset1">
			<data element_type="f32" shape="64, 48, 3, 3" offset="242480" size="110592" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1743">
					<dim>64</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="227" name="/features/unet/encoder.3/encoder.3.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="228" name="onnx::Conv_1744" type="Const" version="opset1">
			<data element_type="f32" shape="64" offset="353072" size="256" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1744">
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="229" name="Constant_11242" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="230" name="ShapeOf_11248" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="231" name="ShapeOf_11240" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="232" name="ShapeOf_11241" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="233" name="Constant_11243" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="234" name="Subtract_11244" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="235" name="Broadcast_11245" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="236" name="Concat_11249" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="237" name="Reshape_11250" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="238" name="/features/unet/encoder.3/encoder.3.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.3/encoder.3.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="239" name="/features/unet/encoder.3/encoder.3.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/encoder.3/encoder.3.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="240" name="onnx::Conv_1746" type="Const" version="opset1">
			<data element_type="f32" shape="64, 64, 3, 3" offset="353328" size="147456" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1746">
					<dim>64</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="241" name="/features/unet/encoder.3/encoder.3.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="242" name="onnx::Conv_1747" type="Const" version="opset1">
			<data element_type="f32" shape="64" offset="500784" size="256" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1747">
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="243" name="Constant_11258" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="244" name="ShapeOf_11264" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="245" name="ShapeOf_11256" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="246" name="ShapeOf_11257" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="247" name="Constant_11259" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="248" name="Subtract_11260" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="249" name="Broadcast_11261" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="250" name="Concat_11265" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="251" name="Reshape_11266" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="252" name="/features/unet/encoder.3/encoder.3.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.3/encoder.3.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="253" name="onnx::Conv_1749" type="Const" version="opset1">
			<data element_type="f32" shape="64, 48, 1, 1" offset="501040" size="12288" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1749">
					<dim>64</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="254" name="/features/unet/encoder.3/encoder.3.0/shortcut/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="255" name="onnx::Conv_1750" type="Const" version="opset1">
			<data element_type="f32" shape="64" offset="513328" size="256" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1750">
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="256" name="Constant_11273" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="257" name="ShapeOf_11279" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="258" name="ShapeOf_11271" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="259" name="ShapeOf_11272" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="260" name="Constant_11274" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="261" name="Subtract_11275" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="262" name="Broadcast_11276" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="263" name="Concat_11280" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="264" name="Reshape_11281" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="265" name="/features/unet/encoder.3/encoder.3.0/shortcut/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.3/encoder.3.0/shortcut/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="266" name="/features/unet/encoder.3/encoder.3.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/encoder.3/encoder.3.0/Add_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="267" name="/features/unet/encoder.3/encoder.3.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/encoder.3/encoder.3.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="268" name="net.features.unet.decoder.0.up.weight" type="Const" version="opset1">
			<data element_type="f32" shape="64, 48, 3, 3" offset="513584" size="110592" />
			<output>
				<port id="0" precision="FP32" names="net.features.unet.decoder.0.up.weight">
					<dim>64</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="269" name="/features/unet/decoder.0/up/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" output_padding="1, 1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.0/up/ConvTranspose_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="270" name="/features/unet/decoder.0/Concat" type="Concat" version="opset1">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.0/Concat_output_0">
					<dim>-1</dim>
					<dim>96</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="271" name="net.features.unet.decoder.0.fuse.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48, 96, 3, 3" offset="624176" size="165888" />
			<output>
				<port id="0" precision="FP32" names="net.features.unet.decoder.0.fuse.weight">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="272" name="/features/unet/decoder.0/fuse/Conv" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.0/fuse/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="273" name="onnx::Conv_1752" type="Const" version="opset1">
			<data element_type="f32" shape="48, 48, 3, 3" offset="790064" size="82944" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1752">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="274" name="/features/unet/decoder.0/blocks/blocks.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="275" name="onnx::Conv_1753" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="873008" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1753">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="276" name="Constant_11296" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="277" name="ShapeOf_11302" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="278" name="ShapeOf_11294" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="279" name="ShapeOf_11295" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="280" name="Constant_11297" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="281" name="Subtract_11298" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="282" name="Broadcast_11299" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="283" name="Concat_11303" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="284" name="Reshape_11304" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="285" name="/features/unet/decoder.0/blocks/blocks.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.0/blocks/blocks.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="286" name="/features/unet/decoder.0/blocks/blocks.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/decoder.0/blocks/blocks.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="287" name="onnx::Conv_1755" type="Const" version="opset1">
			<data element_type="f32" shape="48, 48, 3, 3" offset="873200" size="82944" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1755">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="288" name="/features/unet/decoder.0/blocks/blocks.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="289" name="onnx::Conv_1756" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="956144" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1756">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="290" name="Constant_11312" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="291" name="ShapeOf_11318" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="292" name="ShapeOf_11310" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="293" name="ShapeOf_11311" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="294" name="Constant_11313" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="295" name="Subtract_11314" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="296" name="Broadcast_11315" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="297" name="Concat_11319" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="298" name="Reshape_11320" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="299" name="/features/unet/decoder.0/blocks/blocks.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.0/blocks/blocks.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="300" name="/features/unet/decoder.0/blocks/blocks.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.0/blocks/blocks.0/Add_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="301" name="/features/unet/decoder.0/blocks/blocks.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/decoder.0/blocks/blocks.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="302" name="net.features.unet.decoder.1.up.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48, 32, 3, 3" offset="956336" size="55296" />
			<output>
				<port id="0" precision="FP32" names="net.features.unet.decoder.1.up.weight">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="303" name="/features/unet/decoder.1/up/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" output_padding="1, 1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.1/up/ConvTranspose_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="304" name="/features/unet/decoder.1/Concat" type="Concat" version="opset1">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.1/Concat_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="305" name="net.features.unet.decoder.1.fuse.weight" type="Const" version="opset1">
			<data element_type="f32" shape="32, 64, 3, 3" offset="1011632" size="73728" />
			<output>
				<port id="0" precision="FP32" names="net.features.unet.decoder.1.fuse.weight">
					<dim>32</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="306" name="/features/unet/decoder.1/fuse/Conv" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.1/fuse/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="307" name="onnx::Conv_1758" type="Const" version="opset1">
			<data element_type="f32" shape="32, 32, 3, 3" offset="1085360" size="36864" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1758">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="308" name="/features/unet/decoder.1/blocks/blocks.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="309" name="onnx::Conv_1759" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="1122224" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1759">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="310" name="Constant_11335" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="311" name="ShapeOf_11341" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="312" name="ShapeOf_11333" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="313" name="ShapeOf_11334" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="314" name="Constant_11336" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="315" name="Subtract_11337" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="316" name="Broadcast_11338" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="317" name="Concat_11342" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="318" name="Reshape_11343" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="319" name="/features/unet/decoder.1/blocks/blocks.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.1/blocks/blocks.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="320" name="/features/unet/decoder.1/blocks/blocks.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/decoder.1/blocks/blocks.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="321" name="onnx::Conv_1761" type="Const" version="opset1">
			<data element_type="f32" shape="32, 32, 3, 3" offset="1122352" size="36864" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1761">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="322" name="/features/unet/decoder.1/blocks/blocks.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="323" name="onnx::Conv_1762" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="1159216" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1762">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="324" name="Constant_11351" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="325" name="ShapeOf_11357" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="326" name="ShapeOf_11349" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="327" name="ShapeOf_11350" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="328" name="Constant_11352" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="329" name="Subtract_11353" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="330" name="Broadcast_11354" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="331" name="Concat_11358" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="332" name="Reshape_11359" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="333" name="/features/unet/decoder.1/blocks/blocks.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.1/blocks/blocks.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="334" name="/features/unet/decoder.1/blocks/blocks.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.1/blocks/blocks.0/Add_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="335" name="/features/unet/decoder.1/blocks/blocks.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/decoder.1/blocks/blocks.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="336" name="net.features.unet.decoder.2.up.weight" type="Const" version="opset1">
			<data element_type="f32" shape="32, 16, 3, 3" offset="1159344" size="18432" />
			<output>
				<port id="0" precision="FP32" names="net.features.unet.decoder.2.up.weight">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="337" name="/features/unet/decoder.2/up/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" output_padding="1, 1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.2/up/ConvTranspose_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="338" name="/features/unet/decoder.2/Concat" type="Concat" version="opset1">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.2/Concat_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="339" name="net.features.unet.decoder.2.fuse.weight" type="Const" version="opset1">
			<data element_type="f32" shape="16, 32, 3, 3" offset="1177776" size="18432" />
			<output>
				<port id="0" precision="FP32" names="net.features.unet.decoder.2.fuse.weight">
					<dim>16</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="340" name="/features/unet/decoder.2/fuse/Conv" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.2/fuse/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="341" name="onnx::Conv_1764" type="Const" version="opset1">
			<data element_type="f32" shape="16, 16, 3, 3" offset="1196208" size="9216" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1764">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="342" name="/features/unet/decoder.2/blocks/blocks.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="343" name="onnx::Conv_1765" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="1205424" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1765">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="344" name="Constant_11374" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="345" name="ShapeOf_11380" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="346" name="ShapeOf_11372" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="347" name="ShapeOf_11373" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="348" name="Constant_11375" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="349" name="Subtract_11376" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="350" name="Broadcast_11377" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="351" name="Concat_11381" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="352" name="Reshape_11382" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="353" name="/features/unet/decoder.2/blocks/blocks.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.2/blocks/blocks.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="354" name="/features/unet/decoder.2/blocks/blocks.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/decoder.2/blocks/blocks.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="355" name="onnx::Conv_1767" type="Const" version="opset1">
			<data element_type="f32" shape="16, 16, 3, 3" offset="1205488" size="9216" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1767">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="356" name="/features/unet/decoder.2/blocks/blocks.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="357" name="onnx::Conv_1768" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="1214704" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1768">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="358" name="Constant_11390" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="359" name="ShapeOf_11396" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="360" name="ShapeOf_11388" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="361" name="ShapeOf_11389" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="362" name="Constant_11391" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="363" name="Subtract_11392" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="364" name="Broadcast_11393" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="365" name="Concat_11397" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="366" name="Reshape_11398" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="367" name="/features/unet/decoder.2/blocks/blocks.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.2/blocks/blocks.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="368" name="/features/unet/decoder.2/blocks/blocks.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/unet/decoder.2/blocks/blocks.0/Add_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="369" name="/features/unet/decoder.2/blocks/blocks.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/features/unet/decoder.2/blocks/blocks.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="370" name="net.features.head.weight" type="Const" version="opset1">
			<data element_type="f32" shape="16, 16, 3, 3" offset="1214768" size="9216" />
			<output>
				<port id="0" precision="FP32" names="net.features.head.weight">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="371" name="/features/head/Conv" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/features/head/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="372" name="/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="373" name="/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="374" name="Constant_11407" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="375" name="/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="376" name="/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="377" name="/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Add_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="378" name="/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="379" name="/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Div_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="380" name="/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="381" name="/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="382" name="/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="383" name="/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="384" name="Constant_11587" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="385" name="ShapeOf_11588" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="386" name="Broadcast_11589" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="387" name="/Slice_1" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_1_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="388" name="Constant_11760" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="1223992" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="389" name="/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Transpose_1_output_0">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="390" name="/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="391" name="/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Unsqueeze_1_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="392" name="/Sub/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="393" name="/Sub/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="394" name="/Sub/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="395" name="/Sub/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="396" name="/Sub/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="397" name="/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="398" name="Constant_11416" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="399" name="ShapeOf_11417" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="400" name="Broadcast_11418" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="401" name="/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="402" name="Constant_11756" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="1223992" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="403" name="/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Transpose_output_0">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="404" name="/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="405" name="/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Unsqueeze_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="406" name="/Sub/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="407" name="/Sub/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="408" name="/Sub/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="409" name="/Sub/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="410" name="/Sub/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="411" name="/Sub" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="412" name="/Abs" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="413" name="/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="414" name="/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="415" name="/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="416" name="/Constant_8" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="417" name="/Slice_2" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_2_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="418" name="/Slice_2/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224048" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="419" name="/Slice_2/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224052" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="420" name="/Slice_2/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224048" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="421" name="/Slice_2/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224052" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="422" name="/Slice_2/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="423" name="/Constant_13" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="424" name="/Constant_14" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224056" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="425" name="/Constant_15" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="426" name="/Constant_12" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="427" name="/Slice_3" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_3_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="428" name="/Slice_3/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="429" name="/Slice_3/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="430" name="/Slice_3/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="431" name="/Slice_3/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="432" name="/Slice_3/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="433" name="/Concat_1" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_1_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="434" name="/Sub_1/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="435" name="/Sub_1/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="436" name="/Sub_1/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="437" name="/Sub_1/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="438" name="/Sub_1/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="439" name="/Sub_1" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_1_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="440" name="/Abs_1" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_1_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="441" name="/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="442" name="/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="443" name="/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="444" name="/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="445" name="/Slice_4" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_4_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="446" name="/Slice_4/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224064" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="447" name="/Slice_4/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224068" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="448" name="/Slice_4/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224064" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="449" name="/Slice_4/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224068" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="450" name="/Slice_4/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="451" name="/Constant_21" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_21_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="452" name="/Constant_22" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224072" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="453" name="/Constant_23" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_23_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="454" name="/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="455" name="/Slice_5" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_5_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="456" name="/Slice_5/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="457" name="/Slice_5/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="458" name="/Slice_5/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="459" name="/Slice_5/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="460" name="/Slice_5/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="461" name="/Concat_2" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_2_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="462" name="/Sub_2/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="463" name="/Sub_2/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="464" name="/Sub_2/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="465" name="/Sub_2/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="466" name="/Sub_2/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="467" name="/Sub_2" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_2_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="468" name="/Abs_2" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_2_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="469" name="/Constant_25" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_25_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="470" name="/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="471" name="/Constant_27" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="472" name="/Constant_24" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_24_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="473" name="/Slice_6" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_6_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="474" name="/Slice_6/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224080" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="475" name="/Slice_6/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224084" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="476" name="/Slice_6/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224080" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="477" name="/Slice_6/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224084" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="478" name="/Slice_6/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="479" name="/Constant_29" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_29_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="480" name="/Constant_30" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224088" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_30_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="481" name="/Constant_31" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_31_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="482" name="/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_28_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="483" name="/Slice_7" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_7_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="484" name="/Slice_7/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224096" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="485" name="/Slice_7/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224100" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="486" name="/Slice_7/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224096" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="487" name="/Slice_7/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224100" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="488" name="/Slice_7/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="489" name="/Concat_3" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_3_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="490" name="/Sub_3/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="491" name="/Sub_3/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="492" name="/Sub_3/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="493" name="/Sub_3/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="494" name="/Sub_3/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="495" name="/Sub_3" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_3_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="496" name="/Abs_3" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_3_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="497" name="/Constant_33" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_33_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="498" name="/Constant_34" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224104" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_34_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="499" name="/Constant_35" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_35_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="500" name="/Constant_32" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_32_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="501" name="/Slice_8" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_8_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="502" name="/Slice_8/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224112" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="503" name="/Slice_8/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224116" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="504" name="/Slice_8/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224112" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="505" name="/Slice_8/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224116" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="506" name="/Slice_8/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="507" name="/Constant_37" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_37_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="508" name="/Constant_38" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224120" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_38_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="509" name="/Constant_39" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_39_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="510" name="/Constant_36" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_36_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="511" name="/Slice_9" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_9_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="512" name="/Slice_9/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224096" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="513" name="/Slice_9/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224100" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="514" name="/Slice_9/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224096" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="515" name="/Slice_9/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224100" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="516" name="/Slice_9/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="517" name="/Concat_4" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_4_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="518" name="/Sub_4/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="519" name="/Sub_4/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="520" name="/Sub_4/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="521" name="/Sub_4/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="522" name="/Sub_4/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="523" name="/Sub_4" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_4_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="524" name="/Abs_4" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_4_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="525" name="/Constant_41" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_41_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="526" name="/Constant_42" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224128" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_42_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="527" name="/Constant_43" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_43_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="528" name="/Constant_40" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_40_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="529" name="/Slice_10" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_10_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>5</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="530" name="/Slice_10/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224136" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="531" name="/Slice_10/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224140" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="532" name="/Slice_10/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224136" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="533" name="/Slice_10/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224140" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="534" name="/Slice_10/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>5</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>5</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="535" name="/Constant_45" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_45_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="536" name="/Constant_46" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224144" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_46_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="537" name="/Constant_47" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_47_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="538" name="/Constant_44" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_44_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="539" name="/Slice_11" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_11_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="540" name="/Slice_11/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="541" name="/Slice_11/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224156" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="542" name="/Slice_11/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="543" name="/Slice_11/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224156" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="544" name="/Slice_11/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="545" name="/Concat_5" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>5</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_5_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="546" name="/Sub_5/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="547" name="/Sub_5/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="548" name="/Sub_5/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="549" name="/Sub_5/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="550" name="/Sub_5/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="551" name="/Sub_5" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_5_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="552" name="/Abs_5" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_5_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="553" name="/Constant_49" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_49_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="554" name="/Constant_50" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224160" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_50_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="555" name="/Constant_51" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_51_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="556" name="/Constant_48" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_48_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="557" name="/Slice_12" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_12_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>6</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="558" name="/Slice_12/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224168" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="559" name="/Slice_12/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224172" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="560" name="/Slice_12/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224168" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="561" name="/Slice_12/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224172" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="562" name="/Slice_12/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>6</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>6</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="563" name="/Constant_53" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_53_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="564" name="/Constant_54" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224176" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_54_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="565" name="/Constant_55" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_55_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="566" name="/Constant_52" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_52_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="567" name="/Slice_13" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_13_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="568" name="/Slice_13/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224184" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="569" name="/Slice_13/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224188" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="570" name="/Slice_13/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224184" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="571" name="/Slice_13/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224188" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="572" name="/Slice_13/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="573" name="/Concat_6" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>6</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_6_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="574" name="/Sub_6/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="575" name="/Sub_6/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="576" name="/Sub_6/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="577" name="/Sub_6/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="578" name="/Sub_6/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="579" name="/Sub_6" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_6_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="580" name="/Abs_6" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_6_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="581" name="/Constant_57" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_57_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="582" name="/Constant_58" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224192" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_58_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="583" name="/Constant_59" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_59_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="584" name="/Constant_56" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_56_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="585" name="/Slice_14" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_14_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>7</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="586" name="/Slice_14/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224200" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="587" name="/Slice_14/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224204" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="588" name="/Slice_14/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224200" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="589" name="/Slice_14/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224204" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="590" name="/Slice_14/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>7</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>7</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="591" name="/Constant_61" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_61_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="592" name="/Constant_62" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224208" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_62_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="593" name="/Constant_63" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_63_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="594" name="/Constant_60" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_60_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="595" name="/Slice_15" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_15_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="596" name="/Slice_15/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224216" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="597" name="/Slice_15/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224220" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="598" name="/Slice_15/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224216" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="599" name="/Slice_15/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224220" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="600" name="/Slice_15/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="601" name="/Concat_7" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>7</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_7_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="602" name="/Sub_7/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="603" name="/Sub_7/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="604" name="/Sub_7/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="605" name="/Sub_7/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="606" name="/Sub_7/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="607" name="/Sub_7" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_7_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="608" name="/Abs_7" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_7_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="609" name="/Constant_65" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_65_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="610" name="/Constant_66" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224224" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_66_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="611" name="/Constant_67" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_67_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="612" name="/Constant_64" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_64_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="613" name="/Slice_16" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_16_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>8</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="614" name="/Slice_16/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224232" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="615" name="/Slice_16/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224236" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="616" name="/Slice_16/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224232" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="617" name="/Slice_16/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224236" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="618" name="/Slice_16/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>8</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>8</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="619" name="/Constant_69" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_69_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="620" name="/Constant_70" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224240" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_70_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="621" name="/Constant_71" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_71_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="622" name="/Constant_68" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_68_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="623" name="/Slice_17" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_17_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="624" name="/Slice_17/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224248" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="625" name="/Slice_17/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224252" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="626" name="/Slice_17/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224248" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="627" name="/Slice_17/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224252" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="628" name="/Slice_17/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="629" name="/Concat_8" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>8</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_8_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="630" name="/Sub_8/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="631" name="/Sub_8/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="632" name="/Sub_8/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="633" name="/Sub_8/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="634" name="/Sub_8/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="635" name="/Sub_8" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_8_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="636" name="/Abs_8" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_8_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="637" name="/Constant_73" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_73_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="638" name="/Constant_74" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224256" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_74_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="639" name="/Constant_75" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_75_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="640" name="/Constant_72" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_72_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="641" name="/Slice_18" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_18_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="642" name="/Slice_18/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224264" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="643" name="/Slice_18/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224268" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="644" name="/Slice_18/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224264" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="645" name="/Slice_18/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224268" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="646" name="/Slice_18/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="647" name="/Constant_77" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_77_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="648" name="/Constant_78" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224272" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_78_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="649" name="/Constant_79" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_79_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="650" name="/Constant_76" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_76_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="651" name="/Slice_19" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_19_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="652" name="/Slice_19/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224248" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="653" name="/Slice_19/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224252" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="654" name="/Slice_19/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224248" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="655" name="/Slice_19/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224252" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="656" name="/Slice_19/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="657" name="/Concat_9" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_9_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="658" name="/Sub_9/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="659" name="/Sub_9/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="660" name="/Sub_9/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="661" name="/Sub_9/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="662" name="/Sub_9/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="663" name="/Sub_9" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_9_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="664" name="/Abs_9" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_9_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="665" name="/Constant_81" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_81_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="666" name="/Constant_82" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224280" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_82_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="667" name="/Constant_83" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_83_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="668" name="/Constant_80" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_80_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="669" name="/Slice_20" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_20_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="670" name="/Slice_20/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224288" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="671" name="/Slice_20/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224292" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="672" name="/Slice_20/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224288" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="673" name="/Slice_20/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224292" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="674" name="/Slice_20/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="675" name="/Constant_85" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_85_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="676" name="/Constant_86" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224296" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_86_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="677" name="/Constant_87" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_87_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="678" name="/Constant_84" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_84_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="679" name="/Slice_21" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_21_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="680" name="/Slice_21/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224304" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="681" name="/Slice_21/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224308" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="682" name="/Slice_21/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224304" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="683" name="/Slice_21/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224308" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="684" name="/Slice_21/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="685" name="/Concat_10" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_10_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="686" name="/Sub_10/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="687" name="/Sub_10/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="688" name="/Sub_10/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="689" name="/Sub_10/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="690" name="/Sub_10/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="691" name="/Sub_10" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_10_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="692" name="/Abs_10" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_10_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="693" name="/Constant_89" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_89_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="694" name="/Constant_90" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224312" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_90_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="695" name="/Constant_91" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_91_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="696" name="/Constant_88" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_88_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="697" name="/Slice_22" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_22_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="698" name="/Slice_22/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224320" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="699" name="/Slice_22/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224324" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="700" name="/Slice_22/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224320" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="701" name="/Slice_22/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224324" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="702" name="/Slice_22/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="703" name="/Constant_93" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_93_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="704" name="/Constant_94" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224328" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_94_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="705" name="/Constant_95" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_95_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="706" name="/Constant_92" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_92_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="707" name="/Slice_23" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_23_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="708" name="/Slice_23/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224304" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="709" name="/Slice_23/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224308" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="710" name="/Slice_23/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224304" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="711" name="/Slice_23/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224308" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="712" name="/Slice_23/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="713" name="/Concat_11" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_11_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="714" name="/Sub_11/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="715" name="/Sub_11/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="716" name="/Sub_11/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="717" name="/Sub_11/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="718" name="/Sub_11/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="719" name="/Sub_11" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_11_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="720" name="/Abs_11" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_11_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="721" name="/Constant_97" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_97_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="722" name="/Constant_98" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224336" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_98_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="723" name="/Constant_99" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_99_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="724" name="/Constant_96" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_96_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="725" name="/Slice_24" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_24_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="726" name="/Slice_24/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224344" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="727" name="/Slice_24/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224348" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="728" name="/Slice_24/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224344" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="729" name="/Slice_24/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224348" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="730" name="/Slice_24/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="731" name="/Constant_101" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_101_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="732" name="/Constant_102" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224352" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_102_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="733" name="/Constant_103" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_103_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="734" name="/Constant_100" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_100_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="735" name="/Slice_25" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_25_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="736" name="/Slice_25/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224360" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="737" name="/Slice_25/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224364" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="738" name="/Slice_25/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224360" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="739" name="/Slice_25/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224364" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="740" name="/Slice_25/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="741" name="/Concat_12" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_12_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="742" name="/Sub_12/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="743" name="/Sub_12/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="744" name="/Sub_12/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="745" name="/Sub_12/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="746" name="/Sub_12/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="747" name="/Sub_12" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_12_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="748" name="/Abs_12" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_12_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="749" name="/Constant_105" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_105_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="750" name="/Constant_106" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224368" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_106_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="751" name="/Constant_107" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_107_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="752" name="/Constant_104" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_104_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="753" name="/Slice_26" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_26_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="754" name="/Slice_26/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="755" name="/Slice_26/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224380" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="756" name="/Slice_26/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="757" name="/Slice_26/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224380" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="758" name="/Slice_26/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="759" name="/Constant_109" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_109_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="760" name="/Constant_110" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224384" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_110_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="761" name="/Constant_111" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_111_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="762" name="/Constant_108" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_108_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="763" name="/Slice_27" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_27_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="764" name="/Slice_27/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224360" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="765" name="/Slice_27/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224364" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="766" name="/Slice_27/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224360" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="767" name="/Slice_27/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224364" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="768" name="/Slice_27/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="769" name="/Concat_13" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_13_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="770" name="/Sub_13/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="771" name="/Sub_13/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="772" name="/Sub_13/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="773" name="/Sub_13/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="774" name="/Sub_13/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="775" name="/Sub_13" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_13_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="776" name="/Abs_13" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_13_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="777" name="/Constant_113" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_113_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="778" name="/Constant_114" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224392" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_114_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="779" name="/Constant_115" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_115_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="780" name="/Constant_112" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_112_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="781" name="/Slice_28" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_28_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="782" name="/Slice_28/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224400" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="783" name="/Slice_28/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224404" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="784" name="/Slice_28/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224400" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="785" name="/Slice_28/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224404" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="786" name="/Slice_28/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="787" name="/Constant_117" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_117_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="788" name="/Constant_118" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224408" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_118_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="789" name="/Constant_119" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_119_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="790" name="/Constant_116" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_116_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="791" name="/Slice_29" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_29_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="792" name="/Slice_29/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224360" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="793" name="/Slice_29/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224364" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="794" name="/Slice_29/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224360" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="795" name="/Slice_29/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224364" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="796" name="/Slice_29/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="797" name="/Concat_14" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_14_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="798" name="/Sub_14/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="799" name="/Sub_14/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="800" name="/Sub_14/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="801" name="/Sub_14/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="802" name="/Sub_14/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="803" name="/Sub_14" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_14_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="804" name="/Abs_14" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_14_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="805" name="/Constant_121" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_121_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="806" name="/Constant_122" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224416" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_122_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="807" name="/Constant_123" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_123_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="808" name="/Constant_120" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_120_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="809" name="/Slice_30" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_30_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="810" name="/Slice_30/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224424" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="811" name="/Slice_30/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224428" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="812" name="/Slice_30/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224424" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="813" name="/Slice_30/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224428" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="814" name="/Slice_30/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="815" name="/Constant_125" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_125_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="816" name="/Constant_126" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224432" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_126_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="817" name="/Constant_127" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_127_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="818" name="/Constant_124" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_124_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="819" name="/Slice_31" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_31_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="820" name="/Slice_31/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224440" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="821" name="/Slice_31/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224444" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="822" name="/Slice_31/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224440" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="823" name="/Slice_31/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224444" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="824" name="/Slice_31/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="825" name="/Concat_15" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_15_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="826" name="/Sub_15/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="827" name="/Sub_15/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="828" name="/Sub_15/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="829" name="/Sub_15/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="830" name="/Sub_15/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="831" name="/Sub_15" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_15_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="832" name="/Abs_15" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_15_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="833" name="/Constant_129" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_129_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="834" name="/Constant_130" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224448" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_130_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="835" name="/Constant_131" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_131_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="836" name="/Constant_128" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_128_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="837" name="/Slice_32" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_32_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="838" name="/Slice_32/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224456" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="839" name="/Slice_32/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224460" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="840" name="/Slice_32/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224456" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="841" name="/Slice_32/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224460" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="842" name="/Slice_32/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="843" name="/Constant_133" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_133_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="844" name="/Constant_134" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224464" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_134_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="845" name="/Constant_135" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_135_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="846" name="/Constant_132" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_132_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="847" name="/Slice_33" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_33_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="848" name="/Slice_33/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224440" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="849" name="/Slice_33/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224444" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="850" name="/Slice_33/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224440" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="851" name="/Slice_33/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224444" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="852" name="/Slice_33/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="853" name="/Concat_16" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_16_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="854" name="/Sub_16/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="855" name="/Sub_16/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="856" name="/Sub_16/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="857" name="/Sub_16/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="858" name="/Sub_16/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="859" name="/Sub_16" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_16_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="860" name="/Abs_16" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_16_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="861" name="/Constant_137" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_137_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="862" name="/Constant_138" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224472" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_138_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="863" name="/Constant_139" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_139_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="864" name="/Constant_136" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_136_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="865" name="/Slice_34" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_34_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="866" name="/Slice_34/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224480" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="867" name="/Slice_34/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224484" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="868" name="/Slice_34/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224480" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="869" name="/Slice_34/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224484" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="870" name="/Slice_34/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="871" name="/Constant_141" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_141_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="872" name="/Constant_142" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224488" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_142_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="873" name="/Constant_143" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_143_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="874" name="/Constant_140" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_140_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="875" name="/Slice_35" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_35_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="876" name="/Slice_35/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224496" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="877" name="/Slice_35/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224500" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="878" name="/Slice_35/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224496" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="879" name="/Slice_35/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224500" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="880" name="/Slice_35/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="881" name="/Concat_17" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_17_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="882" name="/Sub_17/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="883" name="/Sub_17/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="884" name="/Sub_17/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="885" name="/Sub_17/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="886" name="/Sub_17/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="887" name="/Sub_17" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_17_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="888" name="/Abs_17" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_17_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="889" name="/Constant_145" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_145_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="890" name="/Constant_146" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224504" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_146_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="891" name="/Constant_147" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_147_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="892" name="/Constant_144" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_144_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="893" name="/Slice_36" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_36_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="894" name="/Slice_36/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224512" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="895" name="/Slice_36/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224516" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="896" name="/Slice_36/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224512" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="897" name="/Slice_36/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224516" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="898" name="/Slice_36/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="899" name="/Constant_149" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_149_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="900" name="/Constant_150" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224520" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_150_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="901" name="/Constant_151" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_151_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="902" name="/Constant_148" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_148_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="903" name="/Slice_37" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_37_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="904" name="/Slice_37/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224528" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="905" name="/Slice_37/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="906" name="/Slice_37/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224528" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="907" name="/Slice_37/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="908" name="/Slice_37/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="909" name="/Concat_18" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_18_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="910" name="/Sub_18/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="911" name="/Sub_18/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="912" name="/Sub_18/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="913" name="/Sub_18/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="914" name="/Sub_18/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="915" name="/Sub_18" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_18_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="916" name="/Abs_18" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_18_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="917" name="/Constant_153" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_153_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="918" name="/Constant_154" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_154_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="919" name="/Constant_155" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_155_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="920" name="/Constant_152" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_152_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="921" name="/Slice_38" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_38_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="922" name="/Slice_38/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224544" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="923" name="/Slice_38/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224548" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="924" name="/Slice_38/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224544" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="925" name="/Slice_38/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224548" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="926" name="/Slice_38/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="927" name="/Constant_157" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_157_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="928" name="/Constant_158" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224552" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_158_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="929" name="/Constant_159" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_159_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="930" name="/Constant_156" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_156_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="931" name="/Slice_39" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_39_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="932" name="/Slice_39/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224528" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="933" name="/Slice_39/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="934" name="/Slice_39/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224528" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="935" name="/Slice_39/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="936" name="/Slice_39/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="937" name="/Concat_19" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_19_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="938" name="/Sub_19/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="939" name="/Sub_19/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="940" name="/Sub_19/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="941" name="/Sub_19/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="942" name="/Sub_19/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="943" name="/Sub_19" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_19_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="944" name="/Abs_19" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_19_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="945" name="/Constant_161" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_161_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="946" name="/Constant_162" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224560" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_162_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="947" name="/Constant_163" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_163_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="948" name="/Constant_160" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_160_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="949" name="/Slice_40" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_40_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="950" name="/Slice_40/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224568" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="951" name="/Slice_40/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224572" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="952" name="/Slice_40/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224568" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="953" name="/Slice_40/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224572" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="954" name="/Slice_40/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="955" name="/Constant_165" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_165_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="956" name="/Constant_166" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224576" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_166_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="957" name="/Constant_167" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_167_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="958" name="/Constant_164" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_164_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="959" name="/Slice_41" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_41_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="960" name="/Slice_41/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224528" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="961" name="/Slice_41/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="962" name="/Slice_41/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224528" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="963" name="/Slice_41/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="964" name="/Slice_41/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="965" name="/Concat_20" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_20_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="966" name="/Sub_20/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="967" name="/Sub_20/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="968" name="/Sub_20/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="969" name="/Sub_20/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="970" name="/Sub_20/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="971" name="/Sub_20" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_20_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="972" name="/Abs_20" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_20_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="973" name="/Constant_169" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_169_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="974" name="/Constant_170" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224584" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_170_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="975" name="/Constant_171" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_171_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="976" name="/Constant_168" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_168_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="977" name="/Slice_42" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_42_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="978" name="/Slice_42/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224592" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="979" name="/Slice_42/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224596" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="980" name="/Slice_42/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224592" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="981" name="/Slice_42/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224596" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="982" name="/Slice_42/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="983" name="/Constant_173" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_173_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="984" name="/Constant_174" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224600" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_174_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="985" name="/Constant_175" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_175_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="986" name="/Constant_172" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_172_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="987" name="/Slice_43" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_43_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="988" name="/Slice_43/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224608" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="989" name="/Slice_43/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224612" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="990" name="/Slice_43/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224608" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="991" name="/Slice_43/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224612" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="992" name="/Slice_43/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="993" name="/Concat_21" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_21_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="994" name="/Sub_21/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="995" name="/Sub_21/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="996" name="/Sub_21/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="997" name="/Sub_21/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="998" name="/Sub_21/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="999" name="/Sub_21" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_21_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1000" name="/Abs_21" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_21_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1001" name="/Constant_177" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_177_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1002" name="/Constant_178" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224616" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_178_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1003" name="/Constant_179" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_179_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1004" name="/Constant_176" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_176_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1005" name="/Slice_44" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_44_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1006" name="/Slice_44/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224624" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1007" name="/Slice_44/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224628" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1008" name="/Slice_44/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224624" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1009" name="/Slice_44/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224628" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1010" name="/Slice_44/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1011" name="/Constant_181" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_181_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1012" name="/Constant_182" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224632" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_182_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1013" name="/Constant_183" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_183_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1014" name="/Constant_180" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_180_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1015" name="/Slice_45" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_45_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1016" name="/Slice_45/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224640" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1017" name="/Slice_45/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224644" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1018" name="/Slice_45/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224640" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1019" name="/Slice_45/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224644" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1020" name="/Slice_45/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1021" name="/Concat_22" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_22_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1022" name="/Sub_22/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1023" name="/Sub_22/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1024" name="/Sub_22/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1025" name="/Sub_22/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1026" name="/Sub_22/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1027" name="/Sub_22" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_22_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1028" name="/Abs_22" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_22_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1029" name="/Constant_185" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_185_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1030" name="/Constant_186" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224648" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_186_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1031" name="/Constant_187" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_187_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1032" name="/Constant_184" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_184_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1033" name="/Slice_46" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_46_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1034" name="/Slice_46/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224656" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1035" name="/Slice_46/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224660" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1036" name="/Slice_46/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224656" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1037" name="/Slice_46/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224660" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1038" name="/Slice_46/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1039" name="/Constant_189" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_189_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1040" name="/Constant_190" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224664" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_190_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1041" name="/Constant_191" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_191_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1042" name="/Constant_188" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_188_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1043" name="/Slice_47" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_47_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1044" name="/Slice_47/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224672" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1045" name="/Slice_47/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224676" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1046" name="/Slice_47/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224672" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1047" name="/Slice_47/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224676" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1048" name="/Slice_47/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1049" name="/Concat_23" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_23_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1050" name="/Sub_23/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1051" name="/Sub_23/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1052" name="/Sub_23/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1053" name="/Sub_23/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1054" name="/Sub_23/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1055" name="/Sub_23" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_23_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1056" name="/Abs_23" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_23_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1057" name="/Constant_193" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_193_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1058" name="/Constant_194" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224680" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_194_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1059" name="/Constant_195" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_195_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1060" name="/Constant_192" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_192_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1061" name="/Slice_48" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_48_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1062" name="/Slice_48/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224688" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1063" name="/Slice_48/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224692" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1064" name="/Slice_48/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224688" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1065" name="/Slice_48/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224692" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1066" name="/Slice_48/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1067" name="/Constant_197" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_197_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1068" name="/Constant_198" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224696" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_198_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1069" name="/Constant_199" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_199_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1070" name="/Constant_196" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_196_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1071" name="/Slice_49" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_49_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1072" name="/Slice_49/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224704" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1073" name="/Slice_49/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224708" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1074" name="/Slice_49/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224704" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1075" name="/Slice_49/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224708" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1076" name="/Slice_49/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1077" name="/Concat_24" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_24_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1078" name="/Sub_24/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1079" name="/Sub_24/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1080" name="/Sub_24/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1081" name="/Sub_24/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1082" name="/Sub_24/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1083" name="/Sub_24" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_24_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1084" name="/Abs_24" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_24_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1085" name="/Constant_201" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_201_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1086" name="/Constant_202" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224712" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_202_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1087" name="/Constant_203" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_203_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1088" name="/Constant_200" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_200_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1089" name="/Slice_50" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_50_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1090" name="/Slice_50/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224720" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1091" name="/Slice_50/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224724" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1092" name="/Slice_50/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224720" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1093" name="/Slice_50/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224724" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1094" name="/Slice_50/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1095" name="/Constant_205" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_205_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1096" name="/Constant_206" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224728" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_206_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1097" name="/Constant_207" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_207_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1098" name="/Constant_204" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_204_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1099" name="/Slice_51" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_51_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1100" name="/Slice_51/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224736" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1101" name="/Slice_51/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224740" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1102" name="/Slice_51/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224736" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1103" name="/Slice_51/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224740" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1104" name="/Slice_51/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1105" name="/Concat_25" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_25_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1106" name="/Sub_25/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1107" name="/Sub_25/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1108" name="/Sub_25/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1109" name="/Sub_25/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1110" name="/Sub_25/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1111" name="/Sub_25" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_25_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1112" name="/Abs_25" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_25_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1113" name="/Constant_209" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_209_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1114" name="/Constant_210" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224744" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_210_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1115" name="/Constant_211" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_211_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1116" name="/Constant_208" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_208_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1117" name="/Slice_52" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_52_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1118" name="/Slice_52/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1119" name="/Slice_52/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224756" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1120" name="/Slice_52/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1121" name="/Slice_52/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224756" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1122" name="/Slice_52/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1123" name="/Constant_213" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_213_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1124" name="/Constant_214" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224760" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_214_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1125" name="/Constant_215" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_215_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1126" name="/Constant_212" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_212_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1127" name="/Slice_53" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_53_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1128" name="/Slice_53/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224768" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1129" name="/Slice_53/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224772" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1130" name="/Slice_53/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224768" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1131" name="/Slice_53/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224772" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1132" name="/Slice_53/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1133" name="/Concat_26" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_26_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1134" name="/Sub_26/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1135" name="/Sub_26/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1136" name="/Sub_26/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1137" name="/Sub_26/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1138" name="/Sub_26/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1139" name="/Sub_26" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_26_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1140" name="/Abs_26" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_26_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1141" name="/Constant_217" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_217_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1142" name="/Constant_218" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224776" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_218_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1143" name="/Constant_219" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_219_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1144" name="/Constant_216" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_216_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1145" name="/Slice_54" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_54_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1146" name="/Slice_54/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224784" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1147" name="/Slice_54/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224788" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1148" name="/Slice_54/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224784" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1149" name="/Slice_54/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224788" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1150" name="/Slice_54/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1151" name="/Constant_221" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_221_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1152" name="/Constant_222" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224792" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_222_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1153" name="/Constant_223" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_223_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1154" name="/Constant_220" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_220_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1155" name="/Slice_55" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_55_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1156" name="/Slice_55/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224800" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1157" name="/Slice_55/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224804" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1158" name="/Slice_55/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224800" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1159" name="/Slice_55/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224804" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1160" name="/Slice_55/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1161" name="/Concat_27" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_27_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1162" name="/Sub_27/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1163" name="/Sub_27/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1164" name="/Sub_27/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1165" name="/Sub_27/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1166" name="/Sub_27/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1167" name="/Sub_27" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_27_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1168" name="/Abs_27" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_27_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1169" name="/Constant_225" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_225_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1170" name="/Constant_226" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224808" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_226_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1171" name="/Constant_227" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_227_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1172" name="/Constant_224" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_224_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1173" name="/Slice_56" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_56_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1174" name="/Slice_56/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224816" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1175" name="/Slice_56/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224820" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1176" name="/Slice_56/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224816" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1177" name="/Slice_56/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224820" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1178" name="/Slice_56/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1179" name="/Constant_229" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_229_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1180" name="/Constant_230" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224824" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_230_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1181" name="/Constant_231" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_231_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1182" name="/Constant_228" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_228_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1183" name="/Slice_57" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_57_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1184" name="/Slice_57/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224832" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1185" name="/Slice_57/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224836" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1186" name="/Slice_57/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224832" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1187" name="/Slice_57/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224836" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1188" name="/Slice_57/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1189" name="/Concat_28" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_28_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1190" name="/Sub_28/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1191" name="/Sub_28/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1192" name="/Sub_28/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1193" name="/Sub_28/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1194" name="/Sub_28/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1195" name="/Sub_28" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_28_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1196" name="/Abs_28" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_28_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1197" name="/Constant_233" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_233_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1198" name="/Constant_234" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224840" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_234_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1199" name="/Constant_235" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_235_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1200" name="/Constant_232" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_232_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1201" name="/Slice_58" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_58_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1202" name="/Slice_58/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224848" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1203" name="/Slice_58/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224852" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1204" name="/Slice_58/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224848" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1205" name="/Slice_58/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224852" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1206" name="/Slice_58/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1207" name="/Constant_237" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_237_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1208" name="/Constant_238" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224856" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_238_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1209" name="/Constant_239" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_239_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1210" name="/Constant_236" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_236_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1211" name="/Slice_59" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_59_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1212" name="/Slice_59/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224864" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1213" name="/Slice_59/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224868" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1214" name="/Slice_59/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224864" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1215" name="/Slice_59/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224868" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1216" name="/Slice_59/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1217" name="/Concat_29" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_29_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1218" name="/Sub_29/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1219" name="/Sub_29/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1220" name="/Sub_29/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1221" name="/Sub_29/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1222" name="/Sub_29/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1223" name="/Sub_29" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_29_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1224" name="/Abs_29" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_29_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1225" name="/Constant_241" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_241_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1226" name="/Constant_242" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224872" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_242_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1227" name="/Constant_243" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_243_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1228" name="/Constant_240" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_240_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1229" name="/Slice_60" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_60_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1230" name="/Slice_60/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224880" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1231" name="/Slice_60/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224884" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1232" name="/Slice_60/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224880" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1233" name="/Slice_60/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224884" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1234" name="/Slice_60/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1235" name="/Constant_245" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_245_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1236" name="/Constant_246" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224888" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_246_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1237" name="/Constant_247" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_247_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1238" name="/Constant_244" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_244_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1239" name="/Slice_61" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_61_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1240" name="/Slice_61/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224864" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1241" name="/Slice_61/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224868" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1242" name="/Slice_61/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224864" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1243" name="/Slice_61/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224868" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1244" name="/Slice_61/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1245" name="/Concat_30" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_30_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1246" name="/Sub_30/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1247" name="/Sub_30/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1248" name="/Sub_30/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1249" name="/Sub_30/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1250" name="/Sub_30/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1251" name="/Sub_30" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_30_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1252" name="/Abs_30" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_30_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1253" name="/Constant_249" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_249_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1254" name="/Constant_250" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224896" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_250_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1255" name="/Constant_251" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_251_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1256" name="/Constant_248" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_248_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1257" name="/Slice_62" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_62_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1258" name="/Slice_62/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224904" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1259" name="/Slice_62/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224908" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1260" name="/Slice_62/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224904" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1261" name="/Slice_62/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224908" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1262" name="/Slice_62/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1263" name="/Constant_253" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_253_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1264" name="/Constant_254" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224912" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_254_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1265" name="/Constant_255" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_255_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1266" name="/Constant_252" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_252_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1267" name="/Slice_63" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_63_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1268" name="/Slice_63/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224920" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1269" name="/Slice_63/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224924" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1270" name="/Slice_63/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224920" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1271" name="/Slice_63/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224924" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1272" name="/Slice_63/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1273" name="/Concat_31" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_31_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1274" name="/Sub_31/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1275" name="/Sub_31/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1276" name="/Sub_31/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1277" name="/Sub_31/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1278" name="/Sub_31/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1279" name="/Sub_31" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_31_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1280" name="/Abs_31" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_31_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1281" name="/Constant_257" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_257_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1282" name="/Constant_258" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_258_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1283" name="/Constant_259" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_259_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1284" name="/Constant_256" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_256_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1285" name="/Slice_64" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_64_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1286" name="/Slice_64/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224936" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1287" name="/Slice_64/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224940" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1288" name="/Slice_64/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224936" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1289" name="/Slice_64/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224940" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1290" name="/Slice_64/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1291" name="/Constant_261" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_261_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1292" name="/Constant_262" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224944" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_262_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1293" name="/Constant_263" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_263_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1294" name="/Constant_260" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_260_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1295" name="/Slice_65" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_65_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1296" name="/Slice_65/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224920" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1297" name="/Slice_65/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224924" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1298" name="/Slice_65/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224920" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1299" name="/Slice_65/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224924" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1300" name="/Slice_65/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1301" name="/Concat_32" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_32_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1302" name="/Sub_32/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1303" name="/Sub_32/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1304" name="/Sub_32/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1305" name="/Sub_32/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1306" name="/Sub_32/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1307" name="/Sub_32" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_32_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1308" name="/Abs_32" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_32_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1309" name="/Constant_265" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_265_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1310" name="/Constant_266" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224952" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_266_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1311" name="/Constant_267" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_267_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1312" name="/Constant_264" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_264_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1313" name="/Slice_66" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_66_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1314" name="/Slice_66/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224960" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1315" name="/Slice_66/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224964" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1316" name="/Slice_66/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224960" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1317" name="/Slice_66/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224964" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1318" name="/Slice_66/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1319" name="/Constant_269" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_269_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1320" name="/Constant_270" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224968" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_270_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1321" name="/Constant_271" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_271_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1322" name="/Constant_268" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_268_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1323" name="/Slice_67" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_67_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1324" name="/Slice_67/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224976" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1325" name="/Slice_67/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224980" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1326" name="/Slice_67/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224976" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1327" name="/Slice_67/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224980" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1328" name="/Slice_67/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1329" name="/Concat_33" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_33_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1330" name="/Sub_33/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1331" name="/Sub_33/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1332" name="/Sub_33/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1333" name="/Sub_33/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1334" name="/Sub_33/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1335" name="/Sub_33" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_33_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1336" name="/Abs_33" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_33_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1337" name="/Constant_273" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_273_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1338" name="/Constant_274" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_274_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1339" name="/Constant_275" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_275_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1340" name="/Constant_272" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_272_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1341" name="/Slice_68" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_68_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1342" name="/Slice_68/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224992" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1343" name="/Slice_68/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224996" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1344" name="/Slice_68/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224992" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1345" name="/Slice_68/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224996" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1346" name="/Slice_68/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1347" name="/Constant_277" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_277_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1348" name="/Constant_278" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225000" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_278_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1349" name="/Constant_279" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_279_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1350" name="/Constant_276" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_276_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1351" name="/Slice_69" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_69_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1352" name="/Slice_69/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224976" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1353" name="/Slice_69/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224980" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1354" name="/Slice_69/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224976" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1355" name="/Slice_69/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224980" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1356" name="/Slice_69/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1357" name="/Concat_34" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_34_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1358" name="/Sub_34/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1359" name="/Sub_34/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1360" name="/Sub_34/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1361" name="/Sub_34/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1362" name="/Sub_34/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1363" name="/Sub_34" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_34_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1364" name="/Abs_34" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_34_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1365" name="/Constant_281" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_281_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1366" name="/Constant_282" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225008" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_282_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1367" name="/Constant_283" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_283_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1368" name="/Constant_280" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_280_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1369" name="/Slice_70" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_70_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1370" name="/Slice_70/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224992" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1371" name="/Slice_70/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224996" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1372" name="/Slice_70/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224992" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1373" name="/Slice_70/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224996" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1374" name="/Slice_70/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1375" name="/Constant_285" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_285_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1376" name="/Constant_286" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225016" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_286_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1377" name="/Constant_287" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_287_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1378" name="/Constant_284" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_284_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1379" name="/Slice_71" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_71_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1380" name="/Slice_71/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1381" name="/Slice_71/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1382" name="/Slice_71/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1383" name="/Slice_71/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1384" name="/Slice_71/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1385" name="/Concat_35" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_35_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1386" name="/Sub_35/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1387" name="/Sub_35/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1388" name="/Sub_35/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1389" name="/Sub_35/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1390" name="/Sub_35/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1391" name="/Sub_35" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_35_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1392" name="/Abs_35" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_35_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1393" name="/Constant_289" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_289_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1394" name="/Constant_290" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225032" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_290_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1395" name="/Constant_291" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_291_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1396" name="/Constant_288" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_288_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1397" name="/Slice_72" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_72_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1398" name="/Slice_72/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224992" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1399" name="/Slice_72/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224996" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1400" name="/Slice_72/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224992" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1401" name="/Slice_72/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224996" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1402" name="/Slice_72/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1403" name="/Constant_293" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_293_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1404" name="/Constant_294" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_294_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1405" name="/Constant_295" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_295_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1406" name="/Constant_292" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_292_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1407" name="/Slice_73" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_73_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1408" name="/Slice_73/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1409" name="/Slice_73/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1410" name="/Slice_73/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225024" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1411" name="/Slice_73/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225028" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1412" name="/Slice_73/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1413" name="/Concat_36" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_36_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1414" name="/Sub_36/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1415" name="/Sub_36/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1416" name="/Sub_36/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1417" name="/Sub_36/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1418" name="/Sub_36/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1419" name="/Sub_36" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_36_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1420" name="/Abs_36" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_36_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1421" name="/Constant_297" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_297_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1422" name="/Constant_298" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225048" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_298_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1423" name="/Constant_299" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_299_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1424" name="/Constant_296" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_296_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1425" name="/Slice_74" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_74_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1426" name="/Slice_74/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225056" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1427" name="/Slice_74/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225060" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1428" name="/Slice_74/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225056" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1429" name="/Slice_74/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225060" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1430" name="/Slice_74/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1431" name="/Constant_301" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_301_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1432" name="/Constant_302" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225064" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_302_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1433" name="/Constant_303" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_303_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1434" name="/Constant_300" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_300_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1435" name="/Slice_75" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_75_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1436" name="/Slice_75/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225072" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1437" name="/Slice_75/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225076" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1438" name="/Slice_75/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225072" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1439" name="/Slice_75/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225076" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1440" name="/Slice_75/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1441" name="/Concat_37" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_37_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1442" name="/Sub_37/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1443" name="/Sub_37/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1444" name="/Sub_37/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1445" name="/Sub_37/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1446" name="/Sub_37/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1447" name="/Sub_37" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_37_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1448" name="/Abs_37" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_37_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1449" name="/Constant_305" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_305_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1450" name="/Constant_306" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225080" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_306_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1451" name="/Constant_307" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_307_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1452" name="/Constant_304" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_304_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1453" name="/Slice_76" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_76_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1454" name="/Slice_76/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225088" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1455" name="/Slice_76/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225092" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1456" name="/Slice_76/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225088" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1457" name="/Slice_76/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225092" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1458" name="/Slice_76/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1459" name="/Constant_309" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_309_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1460" name="/Constant_310" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225096" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_310_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1461" name="/Constant_311" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_311_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1462" name="/Constant_308" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_308_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1463" name="/Slice_77" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_77_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1464" name="/Slice_77/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225072" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1465" name="/Slice_77/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225076" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1466" name="/Slice_77/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225072" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1467" name="/Slice_77/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225076" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1468" name="/Slice_77/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1469" name="/Concat_38" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_38_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1470" name="/Sub_38/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1471" name="/Sub_38/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1472" name="/Sub_38/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1473" name="/Sub_38/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1474" name="/Sub_38/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1475" name="/Sub_38" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_38_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1476" name="/Abs_38" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_38_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1477" name="/Constant_313" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_313_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1478" name="/Constant_314" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225104" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_314_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1479" name="/Constant_315" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_315_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1480" name="/Constant_312" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_312_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1481" name="/Slice_78" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_78_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1482" name="/Slice_78/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225112" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1483" name="/Slice_78/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225116" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1484" name="/Slice_78/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225112" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1485" name="/Slice_78/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225116" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1486" name="/Slice_78/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1487" name="/Constant_317" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_317_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1488" name="/Constant_318" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225120" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_318_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1489" name="/Constant_319" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_319_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1490" name="/Constant_316" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_316_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1491" name="/Slice_79" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_79_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1492" name="/Slice_79/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1493" name="/Slice_79/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1494" name="/Slice_79/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1495" name="/Slice_79/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1496" name="/Slice_79/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1497" name="/Concat_39" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_39_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1498" name="/Sub_39/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1499" name="/Sub_39/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1500" name="/Sub_39/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1501" name="/Sub_39/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1502" name="/Sub_39/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1503" name="/Sub_39" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_39_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1504" name="/Abs_39" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_39_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1505" name="/Constant_321" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_321_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1506" name="/Constant_322" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225136" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_322_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1507" name="/Constant_323" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_323_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1508" name="/Constant_320" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_320_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1509" name="/Slice_80" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_80_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1510" name="/Slice_80/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225144" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1511" name="/Slice_80/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225148" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1512" name="/Slice_80/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225144" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1513" name="/Slice_80/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225148" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1514" name="/Slice_80/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1515" name="/Constant_325" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_325_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1516" name="/Constant_326" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225152" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_326_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1517" name="/Constant_327" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_327_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1518" name="/Constant_324" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_324_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1519" name="/Slice_81" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_81_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1520" name="/Slice_81/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1521" name="/Slice_81/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1522" name="/Slice_81/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1523" name="/Slice_81/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1524" name="/Slice_81/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1525" name="/Concat_40" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_40_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1526" name="/Sub_40/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1527" name="/Sub_40/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1528" name="/Sub_40/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1529" name="/Sub_40/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1530" name="/Sub_40/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1531" name="/Sub_40" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_40_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1532" name="/Abs_40" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_40_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1533" name="/Constant_329" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_329_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1534" name="/Constant_330" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225160" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_330_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1535" name="/Constant_331" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_331_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1536" name="/Constant_328" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_328_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1537" name="/Slice_82" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_82_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1538" name="/Slice_82/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225168" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1539" name="/Slice_82/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225172" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1540" name="/Slice_82/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225168" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1541" name="/Slice_82/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225172" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1542" name="/Slice_82/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1543" name="/Constant_333" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_333_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1544" name="/Constant_334" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225176" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_334_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1545" name="/Constant_335" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_335_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1546" name="/Constant_332" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_332_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1547" name="/Slice_83" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_83_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1548" name="/Slice_83/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1549" name="/Slice_83/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1550" name="/Slice_83/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1551" name="/Slice_83/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1552" name="/Slice_83/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1553" name="/Concat_41" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_41_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1554" name="/Sub_41/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1555" name="/Sub_41/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1556" name="/Sub_41/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1557" name="/Sub_41/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1558" name="/Sub_41/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1559" name="/Sub_41" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_41_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1560" name="/Abs_41" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_41_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1561" name="/Constant_337" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_337_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1562" name="/Constant_338" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225184" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_338_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1563" name="/Constant_339" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_339_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1564" name="/Constant_336" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_336_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1565" name="/Slice_84" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_84_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1566" name="/Slice_84/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225168" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1567" name="/Slice_84/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225172" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1568" name="/Slice_84/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225168" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1569" name="/Slice_84/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225172" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1570" name="/Slice_84/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1571" name="/Constant_341" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_341_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1572" name="/Constant_342" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225192" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_342_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1573" name="/Constant_343" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_343_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1574" name="/Constant_340" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_340_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1575" name="/Slice_85" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_85_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1576" name="/Slice_85/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1577" name="/Slice_85/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1578" name="/Slice_85/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1579" name="/Slice_85/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1580" name="/Slice_85/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1581" name="/Concat_42" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_42_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1582" name="/Sub_42/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1583" name="/Sub_42/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1584" name="/Sub_42/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1585" name="/Sub_42/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1586" name="/Sub_42/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1587" name="/Sub_42" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_42_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1588" name="/Abs_42" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_42_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1589" name="/Constant_345" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_345_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1590" name="/Constant_346" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225200" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_346_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1591" name="/Constant_347" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_347_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1592" name="/Constant_344" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_344_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1593" name="/Slice_86" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_86_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1594" name="/Slice_86/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225168" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1595" name="/Slice_86/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225172" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1596" name="/Slice_86/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225168" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1597" name="/Slice_86/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225172" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1598" name="/Slice_86/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1599" name="/Constant_349" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_349_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1600" name="/Constant_350" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225208" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_350_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1601" name="/Constant_351" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_351_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1602" name="/Constant_348" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_348_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1603" name="/Slice_87" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_87_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1604" name="/Slice_87/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225216" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1605" name="/Slice_87/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225220" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1606" name="/Slice_87/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225216" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1607" name="/Slice_87/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225220" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1608" name="/Slice_87/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1609" name="/Concat_43" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_43_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1610" name="/Sub_43/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1611" name="/Sub_43/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1612" name="/Sub_43/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1613" name="/Sub_43/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1614" name="/Sub_43/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1615" name="/Sub_43" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_43_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1616" name="/Abs_43" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_43_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1617" name="/Constant_353" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_353_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1618" name="/Constant_354" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225224" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_354_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1619" name="/Constant_355" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_355_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1620" name="/Constant_352" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_352_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1621" name="/Slice_88" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_88_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1622" name="/Slice_88/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225232" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1623" name="/Slice_88/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225236" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1624" name="/Slice_88/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225232" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1625" name="/Slice_88/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225236" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1626" name="/Slice_88/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1627" name="/Constant_357" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_357_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1628" name="/Constant_358" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225240" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_358_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1629" name="/Constant_359" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_359_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1630" name="/Constant_356" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_356_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1631" name="/Slice_89" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_89_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1632" name="/Slice_89/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225216" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1633" name="/Slice_89/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225220" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1634" name="/Slice_89/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225216" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1635" name="/Slice_89/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225220" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1636" name="/Slice_89/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1637" name="/Concat_44" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_44_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1638" name="/Sub_44/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1639" name="/Sub_44/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1640" name="/Sub_44/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1641" name="/Sub_44/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1642" name="/Sub_44/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1643" name="/Sub_44" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_44_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1644" name="/Abs_44" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_44_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1645" name="/Constant_361" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_361_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1646" name="/Constant_362" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225248" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_362_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1647" name="/Constant_363" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_363_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1648" name="/Constant_360" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_360_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1649" name="/Slice_90" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_90_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1650" name="/Slice_90/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225256" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1651" name="/Slice_90/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225260" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1652" name="/Slice_90/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225256" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1653" name="/Slice_90/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225260" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1654" name="/Slice_90/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1655" name="/Constant_365" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_365_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1656" name="/Constant_366" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225264" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_366_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1657" name="/Constant_367" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_367_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1658" name="/Constant_364" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_364_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1659" name="/Slice_91" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_91_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1660" name="/Slice_91/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225272" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1661" name="/Slice_91/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225276" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1662" name="/Slice_91/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225272" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1663" name="/Slice_91/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225276" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1664" name="/Slice_91/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1665" name="/Concat_45" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_45_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1666" name="/Sub_45/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1667" name="/Sub_45/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1668" name="/Sub_45/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1669" name="/Sub_45/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1670" name="/Sub_45/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1671" name="/Sub_45" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_45_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1672" name="/Abs_45" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_45_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1673" name="/Constant_369" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_369_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1674" name="/Constant_370" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225280" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_370_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1675" name="/Constant_371" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_371_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1676" name="/Constant_368" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_368_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1677" name="/Slice_92" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_92_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1678" name="/Slice_92/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225288" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1679" name="/Slice_92/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225292" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1680" name="/Slice_92/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225288" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1681" name="/Slice_92/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225292" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1682" name="/Slice_92/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1683" name="/Constant_373" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_373_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1684" name="/Constant_374" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225296" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_374_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1685" name="/Constant_375" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_375_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1686" name="/Constant_372" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_372_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1687" name="/Slice_93" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_93_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1688" name="/Slice_93/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225272" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1689" name="/Slice_93/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225276" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1690" name="/Slice_93/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225272" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1691" name="/Slice_93/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225276" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1692" name="/Slice_93/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1693" name="/Concat_46" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_46_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1694" name="/Sub_46/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1695" name="/Sub_46/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1696" name="/Sub_46/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1697" name="/Sub_46/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1698" name="/Sub_46/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1699" name="/Sub_46" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_46_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1700" name="/Abs_46" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_46_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1701" name="/Constant_377" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_377_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1702" name="/Constant_378" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225304" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_378_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1703" name="/Constant_379" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_379_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1704" name="/Constant_376" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_376_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1705" name="/Slice_94" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_94_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1706" name="/Slice_94/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225312" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1707" name="/Slice_94/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225316" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1708" name="/Slice_94/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225312" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1709" name="/Slice_94/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225316" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1710" name="/Slice_94/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1711" name="/Constant_381" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_381_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1712" name="/Constant_382" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1225320" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_382_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1713" name="/Constant_383" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_383_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1714" name="/Constant_380" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_380_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1715" name="/Slice_95" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/Slice_95_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1716" name="/Slice_95/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225328" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1717" name="/Slice_95/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225332" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1718" name="/Slice_95/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225328" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1719" name="/Slice_95/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225332" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1720" name="/Slice_95/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1721" name="/Concat_47" type="Concat" version="opset1">
			<data axis="3" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Concat_47_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1722" name="/Sub_47/fq_input_1/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1723" name="/Sub_47/fq_input_1/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1724" name="/Sub_47/fq_input_1/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224032" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1725" name="/Sub_47/fq_input_1/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1224036" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1726" name="/Sub_47/fq_input_1" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1727" name="/Sub_47" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Sub_47_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1728" name="/Abs_47" type="Abs" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Abs_47_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1729" name="/Concat_48" type="Concat" version="opset1">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="3" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="4" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="6" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="7" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="8" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="9" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="10" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="11" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="12" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="13" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="14" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="15" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="16" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="17" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="18" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="19" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="20" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="21" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="22" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="23" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="24" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="25" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="26" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="27" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="28" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="29" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="30" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="31" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="32" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="33" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="34" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="35" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="36" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="37" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="38" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="39" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="40" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="41" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="42" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="43" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="44" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="45" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="46" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="47" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="48" precision="FP32" names="/Concat_48_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1730" name="Constant_12378" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="1225336" size="40" />
			<output>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1731" name="/Transpose_2" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Transpose_2_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1732" name="/regularizer/stem/conv/Conv/WithoutBiases/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1733" name="/regularizer/stem/conv/Conv/WithoutBiases/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225380" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1734" name="/regularizer/stem/conv/Conv/WithoutBiases/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1735" name="/regularizer/stem/conv/Conv/WithoutBiases/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225380" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1736" name="/regularizer/stem/conv/Conv/WithoutBiases/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1737" name="Constant_42886" type="Const" version="opset1">
			<data element_type="i8" shape="16, 16, 3, 3, 3" offset="1225384" size="6912" />
			<output>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1738" name="Convert_42887" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1739" name="Constant_42888" type="Const" version="opset1">
			<data element_type="f32" shape="16, 1, 1, 1, 1" offset="1232296" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1740" name="/regularizer/stem/conv/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1741" name="/regularizer/stem/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1742" name="onnx::Conv_1771" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="1232360" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1771">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1743" name="Constant_12385" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1744" name="ShapeOf_12391" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1745" name="ShapeOf_12383" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1746" name="ShapeOf_12384" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1747" name="Constant_12386" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1748" name="Subtract_12387" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1749" name="Broadcast_12388" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1750" name="Concat_12392" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1751" name="Reshape_12393" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1752" name="/regularizer/stem/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/stem/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1753" name="/regularizer/stem/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/stem/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1754" name="/regularizer/stem/relu/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1755" name="/regularizer/stem/relu/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1232424" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1756" name="/regularizer/stem/relu/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1757" name="/regularizer/stem/relu/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1232424" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1758" name="/regularizer/stem/relu/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1759" name="Constant_42890" type="Const" version="opset1">
			<data element_type="i8" shape="16, 16, 3, 3, 3" offset="1232428" size="6912" />
			<output>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1760" name="Convert_42891" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1761" name="Constant_42892" type="Const" version="opset1">
			<data element_type="f32" shape="16, 1, 1, 1, 1" offset="1239340" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1762" name="/regularizer/unet/encoder.0/encoder.0.0/conv1/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1763" name="/regularizer/unet/encoder.0/encoder.0.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1764" name="onnx::Conv_1774" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="1239404" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1774">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1765" name="Constant_12401" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1766" name="ShapeOf_12407" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1767" name="ShapeOf_12399" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1768" name="ShapeOf_12400" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1769" name="Constant_12402" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1770" name="Subtract_12403" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1771" name="Broadcast_12404" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1772" name="Concat_12408" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1773" name="Reshape_12409" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1774" name="/regularizer/unet/encoder.0/encoder.0.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.0/encoder.0.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1775" name="/regularizer/unet/encoder.0/encoder.0.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/encoder.0/encoder.0.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1776" name="/regularizer/unet/encoder.0/encoder.0.0/relu/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1777" name="/regularizer/unet/encoder.0/encoder.0.0/relu/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1239468" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1778" name="/regularizer/unet/encoder.0/encoder.0.0/relu/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1779" name="/regularizer/unet/encoder.0/encoder.0.0/relu/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1239468" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1780" name="/regularizer/unet/encoder.0/encoder.0.0/relu/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1781" name="Constant_42894" type="Const" version="opset1">
			<data element_type="i8" shape="16, 16, 3, 3, 3" offset="1239472" size="6912" />
			<output>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1782" name="Convert_42895" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1783" name="Constant_42896" type="Const" version="opset1">
			<data element_type="f32" shape="16, 1, 1, 1, 1" offset="1246384" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1784" name="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1785" name="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1786" name="onnx::Conv_1777" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="1246448" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1777">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1787" name="Constant_12417" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1788" name="ShapeOf_12423" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1789" name="ShapeOf_12415" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1790" name="ShapeOf_12416" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1791" name="Constant_12418" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1792" name="Subtract_12419" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1793" name="Broadcast_12420" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1794" name="Concat_12424" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1795" name="Reshape_12425" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1796" name="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1797" name="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246512" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1798" name="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246516" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1799" name="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246512" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1800" name="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246516" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1801" name="/regularizer/unet/encoder.0/encoder.0.0/conv2/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1802" name="/regularizer/unet/encoder.0/encoder.0.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.0/encoder.0.0/Add_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1803" name="/regularizer/unet/encoder.0/encoder.0.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/encoder.0/encoder.0.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1804" name="/regularizer/unet/encoder.0/encoder.0.0/relu_1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246520" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1805" name="/regularizer/unet/encoder.0/encoder.0.0/relu_1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246524" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1806" name="/regularizer/unet/encoder.0/encoder.0.0/relu_1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246520" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1807" name="/regularizer/unet/encoder.0/encoder.0.0/relu_1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246524" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1808" name="/regularizer/unet/encoder.0/encoder.0.0/relu_1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1809" name="Constant_42898" type="Const" version="opset1">
			<data element_type="i8" shape="32, 16, 3, 3, 3" offset="1246528" size="13824" />
			<output>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1810" name="Convert_42899" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1811" name="Constant_42900" type="Const" version="opset1">
			<data element_type="f32" shape="32, 1, 1, 1, 1" offset="1260352" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1812" name="/regularizer/unet/encoder.1/encoder.1.0/conv1/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1813" name="/regularizer/unet/encoder.1/encoder.1.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1814" name="onnx::Conv_1780" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="1260480" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1780">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="1815" name="Constant_12434" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1816" name="ShapeOf_12440" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1817" name="ShapeOf_12432" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1818" name="ShapeOf_12433" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1819" name="Constant_12435" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1820" name="Subtract_12436" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1821" name="Broadcast_12437" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1822" name="Concat_12441" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1823" name="Reshape_12442" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1824" name="/regularizer/unet/encoder.1/encoder.1.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.1/encoder.1.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1825" name="/regularizer/unet/encoder.1/encoder.1.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/encoder.1/encoder.1.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1826" name="/regularizer/unet/encoder.1/encoder.1.0/relu/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1827" name="/regularizer/unet/encoder.1/encoder.1.0/relu/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1260608" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1828" name="/regularizer/unet/encoder.1/encoder.1.0/relu/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1829" name="/regularizer/unet/encoder.1/encoder.1.0/relu/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1260608" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1830" name="/regularizer/unet/encoder.1/encoder.1.0/relu/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1831" name="Constant_42902" type="Const" version="opset1">
			<data element_type="i8" shape="32, 32, 3, 3, 3" offset="1260612" size="27648" />
			<output>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1832" name="Convert_42903" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1833" name="Constant_42904" type="Const" version="opset1">
			<data element_type="f32" shape="32, 1, 1, 1, 1" offset="1288260" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1834" name="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1835" name="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1836" name="onnx::Conv_1783" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="1288388" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1783">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="1837" name="Constant_12450" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1838" name="ShapeOf_12456" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1839" name="ShapeOf_12448" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1840" name="ShapeOf_12449" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1841" name="Constant_12451" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1842" name="Subtract_12452" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1843" name="Broadcast_12453" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1844" name="Concat_12457" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1845" name="Reshape_12458" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1846" name="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1847" name="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1288516" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1848" name="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1288520" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1849" name="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1288516" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1850" name="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1288520" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1851" name="/regularizer/unet/encoder.1/encoder.1.0/conv2/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1852" name="Constant_42906" type="Const" version="opset1">
			<data element_type="i8" shape="32, 16, 1, 1, 1" offset="1288524" size="512" />
			<output>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1853" name="Convert_42907" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1854" name="Constant_42908" type="Const" version="opset1">
			<data element_type="f32" shape="32, 1, 1, 1, 1" offset="1289036" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1855" name="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1856" name="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1857" name="onnx::Conv_1786" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="1289164" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1786">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="1858" name="Constant_12465" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1859" name="ShapeOf_12471" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1860" name="ShapeOf_12463" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1861" name="ShapeOf_12464" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1862" name="Constant_12466" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1863" name="Subtract_12467" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1864" name="Broadcast_12468" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1865" name="Concat_12472" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1866" name="Reshape_12473" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1867" name="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1868" name="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289292" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1869" name="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289296" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1870" name="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289292" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1871" name="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289296" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1872" name="/regularizer/unet/encoder.1/encoder.1.0/shortcut/conv/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1873" name="/regularizer/unet/encoder.1/encoder.1.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.1/encoder.1.0/Add_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1874" name="/regularizer/unet/encoder.1/encoder.1.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/encoder.1/encoder.1.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1875" name="/regularizer/unet/encoder.1/encoder.1.0/relu_1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289300" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1876" name="/regularizer/unet/encoder.1/encoder.1.0/relu_1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289304" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1877" name="/regularizer/unet/encoder.1/encoder.1.0/relu_1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289300" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1878" name="/regularizer/unet/encoder.1/encoder.1.0/relu_1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289304" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1879" name="/regularizer/unet/encoder.1/encoder.1.0/relu_1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1880" name="Constant_42910" type="Const" version="opset1">
			<data element_type="i8" shape="48, 32, 3, 3, 3" offset="1289308" size="41472" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1881" name="Convert_42911" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1882" name="Constant_42912" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="1330780" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1883" name="/regularizer/unet/encoder.2/encoder.2.0/conv1/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1884" name="/regularizer/unet/encoder.2/encoder.2.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1885" name="onnx::Conv_1789" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="1330972" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1789">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1886" name="Constant_12482" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1887" name="ShapeOf_12488" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1888" name="ShapeOf_12480" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1889" name="ShapeOf_12481" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1890" name="Constant_12483" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1891" name="Subtract_12484" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1892" name="Broadcast_12485" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1893" name="Concat_12489" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1894" name="Reshape_12490" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1895" name="/regularizer/unet/encoder.2/encoder.2.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.2/encoder.2.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1896" name="/regularizer/unet/encoder.2/encoder.2.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/encoder.2/encoder.2.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1897" name="/regularizer/unet/encoder.2/encoder.2.0/relu/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1898" name="/regularizer/unet/encoder.2/encoder.2.0/relu/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1331164" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1899" name="/regularizer/unet/encoder.2/encoder.2.0/relu/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1900" name="/regularizer/unet/encoder.2/encoder.2.0/relu/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1331164" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1901" name="/regularizer/unet/encoder.2/encoder.2.0/relu/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1902" name="Constant_42914" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 3, 3, 3" offset="1331168" size="62208" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1903" name="Convert_42915" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1904" name="Constant_42916" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="1393376" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1905" name="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1906" name="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1907" name="onnx::Conv_1792" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="1393568" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1792">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1908" name="Constant_12498" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1909" name="ShapeOf_12504" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1910" name="ShapeOf_12496" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1911" name="ShapeOf_12497" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1912" name="Constant_12499" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1913" name="Subtract_12500" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1914" name="Broadcast_12501" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1915" name="Concat_12505" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1916" name="Reshape_12506" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1917" name="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1918" name="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1393760" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1919" name="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1393764" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1920" name="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1393760" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1921" name="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1393764" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1922" name="/regularizer/unet/encoder.2/encoder.2.0/conv2/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1923" name="Constant_42918" type="Const" version="opset1">
			<data element_type="i8" shape="48, 32, 1, 1, 1" offset="1393768" size="1536" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1924" name="Convert_42919" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1925" name="Constant_42920" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="1395304" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1926" name="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1927" name="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1928" name="onnx::Conv_1795" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="1395496" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1795">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1929" name="Constant_12513" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1930" name="ShapeOf_12519" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1931" name="ShapeOf_12511" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1932" name="ShapeOf_12512" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1933" name="Constant_12514" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1934" name="Subtract_12515" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1935" name="Broadcast_12516" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1936" name="Concat_12520" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1937" name="Reshape_12521" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1938" name="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1939" name="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1395688" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1940" name="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1395692" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1941" name="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1395688" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1942" name="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1395692" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1943" name="/regularizer/unet/encoder.2/encoder.2.0/shortcut/conv/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1944" name="/regularizer/unet/encoder.2/encoder.2.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/encoder.2/encoder.2.0/Add_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1945" name="/regularizer/unet/encoder.2/encoder.2.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/encoder.2/encoder.2.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1946" name="/regularizer/unet/encoder.2/encoder.2.0/relu_1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1947" name="/regularizer/unet/encoder.2/encoder.2.0/relu_1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1395696" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1948" name="/regularizer/unet/encoder.2/encoder.2.0/relu_1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1949" name="/regularizer/unet/encoder.2/encoder.2.0/relu_1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1395696" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1950" name="/regularizer/unet/encoder.2/encoder.2.0/relu_1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1951" name="Constant_42922" type="Const" version="opset1">
			<data element_type="i8" shape="48, 32, 3, 3, 3" offset="1395700" size="41472" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1952" name="Convert_42923" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1953" name="Constant_42924" type="Const" version="opset1">
			<data element_type="f32" shape="1, 32, 1, 1, 1" offset="1437172" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1954" name="/regularizer/unet/decoder.0/up/ConvTranspose/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1955" name="/regularizer/unet/decoder.0/up/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" output_padding="1, 1, 1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>6</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.0/up/ConvTranspose_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1956" name="/regularizer/unet/decoder.0/up/ConvTranspose/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289300" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1957" name="/regularizer/unet/decoder.0/up/ConvTranspose/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289304" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1958" name="/regularizer/unet/decoder.0/up/ConvTranspose/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289300" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1959" name="/regularizer/unet/decoder.0/up/ConvTranspose/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1289304" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1960" name="/regularizer/unet/decoder.0/up/ConvTranspose/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1961" name="/regularizer/unet/decoder.0/Concat" type="Concat" version="opset1">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.0/Concat_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1962" name="Constant_42926" type="Const" version="opset1">
			<data element_type="i8" shape="32, 64, 3, 3, 3" offset="1437300" size="55296" />
			<output>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1963" name="Convert_42927" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1964" name="Constant_42928" type="Const" version="opset1">
			<data element_type="f32" shape="32, 1, 1, 1, 1" offset="1492596" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1965" name="/regularizer/unet/decoder.0/fuse/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>32</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1966" name="/regularizer/unet/decoder.0/fuse/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.0/fuse/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1967" name="/regularizer/unet/decoder.0/fuse/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1492724" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1968" name="/regularizer/unet/decoder.0/fuse/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1492728" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1969" name="/regularizer/unet/decoder.0/fuse/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1492724" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1970" name="/regularizer/unet/decoder.0/fuse/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1492728" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1971" name="/regularizer/unet/decoder.0/fuse/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1972" name="Constant_42930" type="Const" version="opset1">
			<data element_type="i8" shape="32, 32, 3, 3, 3" offset="1492732" size="27648" />
			<output>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1973" name="Convert_42931" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1974" name="Constant_42932" type="Const" version="opset1">
			<data element_type="f32" shape="32, 1, 1, 1, 1" offset="1520380" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1975" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv1/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1976" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1977" name="onnx::Conv_1798" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="1520508" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1798">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="1978" name="Constant_12536" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1979" name="ShapeOf_12542" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1980" name="ShapeOf_12534" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1981" name="ShapeOf_12535" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1982" name="Constant_12537" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1983" name="Subtract_12538" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1984" name="Broadcast_12539" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1985" name="Concat_12543" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1986" name="Reshape_12544" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1987" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.0/blocks/blocks.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1988" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/decoder.0/blocks/blocks.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1989" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1990" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1520636" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1991" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1992" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1520636" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1993" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1994" name="Constant_42934" type="Const" version="opset1">
			<data element_type="i8" shape="32, 32, 3, 3, 3" offset="1520640" size="27648" />
			<output>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1995" name="Convert_42935" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1996" name="Constant_42936" type="Const" version="opset1">
			<data element_type="f32" shape="32, 1, 1, 1, 1" offset="1548288" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1997" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1998" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1999" name="onnx::Conv_1801" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="1548416" size="128" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1801">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="2000" name="Constant_12552" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2001" name="ShapeOf_12558" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2002" name="ShapeOf_12550" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2003" name="ShapeOf_12551" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2004" name="Constant_12553" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2005" name="Subtract_12554" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2006" name="Broadcast_12555" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2007" name="Concat_12559" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2008" name="Reshape_12560" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2009" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2010" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1548544" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2011" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1548548" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2012" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1548544" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2013" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1548548" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2014" name="/regularizer/unet/decoder.0/blocks/blocks.0/conv2/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2015" name="/regularizer/unet/decoder.0/blocks/blocks.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.0/blocks/blocks.0/Add_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2016" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/decoder.0/blocks/blocks.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2017" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu_1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2018" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu_1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1548552" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2019" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu_1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2020" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu_1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1548552" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2021" name="/regularizer/unet/decoder.0/blocks/blocks.0/relu_1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2022" name="Constant_42938" type="Const" version="opset1">
			<data element_type="i8" shape="32, 16, 3, 3, 3" offset="1548556" size="13824" />
			<output>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2023" name="Convert_42939" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2024" name="Constant_42940" type="Const" version="opset1">
			<data element_type="f32" shape="1, 16, 1, 1, 1" offset="1562380" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2025" name="/regularizer/unet/decoder.1/up/ConvTranspose/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2026" name="/regularizer/unet/decoder.1/up/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" output_padding="1, 1, 1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>12</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>32</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.1/up/ConvTranspose_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2027" name="/regularizer/unet/decoder.1/up/ConvTranspose/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246520" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2028" name="/regularizer/unet/decoder.1/up/ConvTranspose/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246524" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2029" name="/regularizer/unet/decoder.1/up/ConvTranspose/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246520" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2030" name="/regularizer/unet/decoder.1/up/ConvTranspose/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1246524" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2031" name="/regularizer/unet/decoder.1/up/ConvTranspose/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2032" name="/regularizer/unet/decoder.1/Concat" type="Concat" version="opset1">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.1/Concat_output_0">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2033" name="Constant_42942" type="Const" version="opset1">
			<data element_type="i8" shape="16, 32, 3, 3, 3" offset="1562444" size="13824" />
			<output>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2034" name="Convert_42943" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2035" name="Constant_42944" type="Const" version="opset1">
			<data element_type="f32" shape="16, 1, 1, 1, 1" offset="1576268" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2036" name="/regularizer/unet/decoder.1/fuse/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>16</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2037" name="/regularizer/unet/decoder.1/fuse/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>32</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>32</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.1/fuse/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2038" name="/regularizer/unet/decoder.1/fuse/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1576332" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2039" name="/regularizer/unet/decoder.1/fuse/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1576336" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2040" name="/regularizer/unet/decoder.1/fuse/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1576332" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2041" name="/regularizer/unet/decoder.1/fuse/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1576336" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2042" name="/regularizer/unet/decoder.1/fuse/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2043" name="Constant_42946" type="Const" version="opset1">
			<data element_type="i8" shape="16, 16, 3, 3, 3" offset="1576340" size="6912" />
			<output>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2044" name="Convert_42947" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2045" name="Constant_42948" type="Const" version="opset1">
			<data element_type="f32" shape="16, 1, 1, 1, 1" offset="1583252" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2046" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv1/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2047" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv1/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2048" name="onnx::Conv_1804" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="1583316" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1804">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="2049" name="Constant_12575" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2050" name="ShapeOf_12581" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2051" name="ShapeOf_12573" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2052" name="ShapeOf_12574" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2053" name="Constant_12576" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2054" name="Subtract_12577" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2055" name="Broadcast_12578" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2056" name="Concat_12582" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2057" name="Reshape_12583" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2058" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv1/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.1/blocks/blocks.0/conv1/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2059" name="/regularizer/unet/decoder.1/blocks/blocks.0/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/decoder.1/blocks/blocks.0/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2060" name="/regularizer/unet/decoder.1/blocks/blocks.0/relu/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2061" name="/regularizer/unet/decoder.1/blocks/blocks.0/relu/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1583380" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2062" name="/regularizer/unet/decoder.1/blocks/blocks.0/relu/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1225376" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2063" name="/regularizer/unet/decoder.1/blocks/blocks.0/relu/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1583380" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2064" name="/regularizer/unet/decoder.1/blocks/blocks.0/relu/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2065" name="Constant_42950" type="Const" version="opset1">
			<data element_type="i8" shape="16, 16, 3, 3, 3" offset="1583384" size="6912" />
			<output>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2066" name="Convert_42951" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2067" name="Constant_42952" type="Const" version="opset1">
			<data element_type="f32" shape="16, 1, 1, 1, 1" offset="1590296" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2068" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2069" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>16</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2070" name="onnx::Conv_1807" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="1590360" size="64" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1807">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="2071" name="Constant_12591" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2072" name="ShapeOf_12597" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2073" name="ShapeOf_12589" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2074" name="ShapeOf_12590" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2075" name="Constant_12592" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2076" name="Subtract_12593" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2077" name="Broadcast_12594" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2078" name="Concat_12598" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2079" name="Reshape_12599" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2080" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2081" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1590424" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2082" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1590428" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2083" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1590424" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2084" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1590428" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2085" name="/regularizer/unet/decoder.1/blocks/blocks.0/conv2/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2086" name="/regularizer/unet/decoder.1/blocks/blocks.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/unet/decoder.1/blocks/blocks.0/Add_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2087" name="/regularizer/unet/decoder.1/blocks/blocks.0/relu_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/unet/decoder.1/blocks/blocks.0/relu_1/Relu_output_0">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2088" name="net.regularizer.head.weight" type="Const" version="opset1">
			<data element_type="f32" shape="8, 16, 3, 3, 3" offset="1590432" size="13824" />
			<output>
				<port id="0" precision="FP32" names="net.regularizer.head.weight">
					<dim>8</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2089" name="/regularizer/head/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>8</dim>
					<dim>16</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/head/Conv_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2090" name="/regularizer/head/Conv/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1604256" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2091" name="/regularizer/head/Conv/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1604260" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2092" name="/regularizer/head/Conv/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1604256" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2093" name="/regularizer/head/Conv/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1604260" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2094" name="/regularizer/head/Conv/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2095" name="/regularizer/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/regularizer/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2096" name="/regularizer/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2097" name="/regularizer/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224160" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2098" name="/regularizer/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224128" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2099" name="/regularizer/Mod" type="FloorMod" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/regularizer/Mod_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2100" name="/regularizer/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2101" name="/regularizer/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/regularizer/Reshape_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2102" name="Constant_12613" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2103" name="ShapeOf_12614" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2104" name="Broadcast_12615" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2105" name="Constant_12619" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2106" name="/regularizer/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/regularizer/Slice_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2107" name="/regularizer/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="1604264" size="24" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_7_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2108" name="/regularizer/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2109" name="/regularizer/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/regularizer/Add_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2110" name="/regularizer/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2111" name="/regularizer/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/regularizer/Reshape_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2112" name="/regularizer/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1604288" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2113" name="Constant_12626" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2114" name="ShapeOf_12627" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2115" name="Broadcast_12628" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2116" name="Constant_12632" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2117" name="/regularizer/Slice_1" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/regularizer/Slice_1_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2118" name="/regularizer/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/regularizer/Concat_output_0">
					<dim>7</dim>
				</port>
			</output>
		</layer>
		<layer id="2119" name="/regularizer/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>7</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/Reshape_2_output_0">
					<dim>-1</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2120" name="Constant_12637" type="Const" version="opset1">
			<data element_type="i64" shape="7" offset="1604296" size="56" />
			<output>
				<port id="0" precision="I64">
					<dim>7</dim>
				</port>
			</output>
		</layer>
		<layer id="2121" name="/regularizer/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>24</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>7</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/Transpose_output_0">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="2122" name="/regularizer/Shape_1" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/regularizer/Shape_1_output_0">
					<dim>7</dim>
				</port>
			</output>
		</layer>
		<layer id="2123" name="/regularizer/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2124" name="/regularizer/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224128" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2125" name="Constant_12643" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2126" name="ShapeOf_12644" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2127" name="Broadcast_12645" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2128" name="/regularizer/Constant_8" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2129" name="/regularizer/Slice_2" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>7</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/regularizer/Slice_2_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2130" name="/regularizer/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224056" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2131" name="/regularizer/Concat_1" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/regularizer/Concat_1_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="2132" name="/regularizer/Reshape_3" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/Reshape_3_output_0">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2133" name="/regularizer/Shape_2" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/regularizer/Shape_2_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="2134" name="/regularizer/Constant_13" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2135" name="/regularizer/Constant_14" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2136" name="Constant_12657" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2137" name="ShapeOf_12658" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2138" name="Broadcast_12659" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2139" name="/regularizer/Constant_12" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2140" name="/regularizer/Slice_3" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/regularizer/Slice_3_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2141" name="/regularizer/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224056" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2142" name="/regularizer/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224128" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2143" name="/regularizer/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224160" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2144" name="Constant_12667" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2145" name="ShapeOf_12668" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2146" name="Broadcast_12669" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2147" name="/regularizer/Constant_15" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2148" name="/regularizer/Slice_4" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/regularizer/Slice_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2149" name="/regularizer/Concat_2" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/regularizer/Concat_2_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2150" name="/regularizer/Reshape_4" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>2</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/Reshape_4_output_0">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2151" name="/regularizer/Shape_3" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/regularizer/Shape_3_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2152" name="/regularizer/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2153" name="/regularizer/Constant_21" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_21_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2154" name="Constant_12681" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2155" name="ShapeOf_12682" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2156" name="Broadcast_12683" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2157" name="/regularizer/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2158" name="/regularizer/Slice_5" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/regularizer/Slice_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2159" name="/regularizer/Constant_25" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224056" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_25_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2160" name="/regularizer/Constant_23" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224040" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_23_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2161" name="/regularizer/Constant_24" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1224128" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_24_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2162" name="Constant_12691" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2163" name="ShapeOf_12692" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2164" name="Broadcast_12693" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2165" name="/regularizer/Constant_22" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1223984" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/Constant_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2166" name="/regularizer/Slice_6" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/regularizer/Slice_6_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="2167" name="/regularizer/Concat_3" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/regularizer/Concat_3_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="2168" name="/regularizer/Reshape_5" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>24</dim>
					<dim>2</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/Reshape_5_output_0">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2169" name="onnx::Conv_1809" type="Const" version="opset1">
			<data element_type="f32" shape="8, 16, 1, 1, 1" offset="1604352" size="512" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1809">
					<dim>8</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2170" name="/regularizer/fine/hidden/conv/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>16</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>8</dim>
					<dim>16</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2171" name="onnx::Conv_1810" type="Const" version="opset1">
			<data element_type="f32" shape="8" offset="1604864" size="32" />
			<output>
				<port id="0" precision="FP32" names="onnx::Conv_1810">
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="2172" name="Constant_12706" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2173" name="ShapeOf_12712" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2174" name="ShapeOf_12704" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2175" name="ShapeOf_12705" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2176" name="Constant_12707" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="936" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2177" name="Subtract_12708" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2178" name="Broadcast_12709" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="2179" name="Concat_12713" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="2180" name="Reshape_12714" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2181" name="/regularizer/fine/hidden/conv/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/fine/hidden/conv/Conv_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2182" name="/regularizer/fine/hidden/relu/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/regularizer/fine/hidden/relu/Relu_output_0">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2183" name="net.regularizer.fine.out.weight" type="Const" version="opset1">
			<data element_type="f32" shape="1, 8, 1, 1, 1" offset="1604896" size="32" />
			<output>
				<port id="0" precision="FP32" names="net.regularizer.fine.out.weight">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2184" name="/regularizer/fine/out/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>8</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>8</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/fine/out/Conv_output_0">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2185" name="/regularizer/fine/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="928" size="8" />
			<output>
				<port id="0" precision="I64" names="/regularizer/fine/Constant_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="2186" name="/regularizer/fine/Squeeze" type="Squeeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/regularizer/fine/Squeeze_output_0">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2187" name="/regularizer/fine/Squeeze/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1604928" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2188" name="/regularizer/fine/Squeeze/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1604932" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2189" name="/regularizer/fine/Squeeze/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1604928" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2190" name="/regularizer/fine/Squeeze/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1604932" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="2191" name="/regularizer/fine/Squeeze/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2192" name="score" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="score">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="2193" name="score/sink_port_0" type="Result" version="opset1" output_names="score">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>48</dim>
					<dim>-1</dim>
					<dim>-1</dim>
				</port>
			</input>
		</layer>
	</layers>
	<edges>
		<edge from-layer="0" from-port="0" to-layer="3" to-port="0" />
		<edge from-layer="1" from-port="0" to-layer="9" to-port="0" />
		<edge from-layer="2" from-port="0" to-layer="3" to-port="1" />
		<edge from-layer="3" from-port="2" to-layer="5" to-port="0" />
		<edge from-layer="4" from-port="0" to-layer="5" to-port="1" />
		<edge from-layer="5" from-port="2" to-layer="7" to-port="0" />
		<edge from-layer="6" from-port="0" to-layer="7" to-port="1" />
		<edge from-layer="7" from-port="2" to-layer="14" to-port="0" />
		<edge from-layer="8" from-port="0" to-layer="9" to-port="1" />
		<edge from-layer="9" from-port="2" to-layer="11" to-port="0" />
		<edge from-layer="10" from-port="0" to-layer="11" to-port="1" />
		<edge from-layer="11" from-port="2" to-layer="13" to-port="0" />
		<edge from-layer="12" from-port="0" to-layer="13" to-port="1" />
		<edge from-layer="13" from-port="2" to-layer="14" to-port="1" />
		<edge from-layer="14" from-port="2" to-layer="16" to-port="0" />
		<edge from-layer="15" from-port="0" to-layer="16" to-port="1" />
		<edge from-layer="16" from-port="2" to-layer="20" to-port="0" />
		<edge from-layer="16" from-port="2" to-layer="27" to-port="0" />
		<edge from-layer="17" from-port="0" to-layer="19" to-port="0" />
		<edge from-layer="17" from-port="0" to-layer="26" to-port="0" />
		<edge from-layer="18" from-port="0" to-layer="24" to-port="0" />
		<edge from-layer="18" from-port="0" to-layer="25" to-port="0" />
		<edge from-layer="19" from-port="1" to-layer="25" to-port="1" />
		<edge from-layer="20" from-port="1" to-layer="21" to-port="0" />
		<edge from-layer="21" from-port="1" to-layer="23" to-port="0" />
		<edge from-layer="22" from-port="0" to-layer="23" to-port="1" />
		<edge from-layer="23" from-port="2" to-layer="24" to-port="1" />
		<edge from-layer="24" from-port="2" to-layer="25" to-port="2" />
		<edge from-layer="25" from-port="3" to-layer="26" to-port="1" />
		<edge from-layer="26" from-port="2" to-layer="27" to-port="1" />
		<edge from-layer="27" from-port="2" to-layer="28" to-port="0" />
		<edge from-layer="28" from-port="1" to-layer="30" to-port="0" />
		<edge from-layer="28" from-port="1" to-layer="56" to-port="1" />
		<edge from-layer="29" from-port="0" to-layer="30" to-port="1" />
		<edge from-layer="30" from-port="2" to-layer="34" to-port="0" />
		<edge from-layer="30" from-port="2" to-layer="41" to-port="0" />
		<edge from-layer="31" from-port="0" to-layer="33" to-port="0" />
		<edge from-layer="31" from-port="0" to-layer="40" to-port="0" />
		<edge from-layer="32" from-port="0" to-layer="38" to-port="0" />
		<edge from-layer="32" from-port="0" to-layer="39" to-port="0" />
		<edge from-layer="33" from-port="1" to-layer="39" to-port="1" />
		<edge from-layer="34" from-port="1" to-layer="35" to-port="0" />
		<edge from-layer="35" from-port="1" to-layer="37" to-port="0" />
		<edge from-layer="36" from-port="0" to-layer="37" to-port="1" />
		<edge from-layer="37" from-port="2" to-layer="38" to-port="1" />
		<edge from-layer="38" from-port="2" to-layer="39" to-port="2" />
		<edge from-layer="39" from-port="3" to-layer="40" to-port="1" />
		<edge from-layer="40" from-port="2" to-layer="41" to-port="1" />
		<edge from-layer="41" from-port="2" to-layer="42" to-port="0" />
		<edge from-layer="42" from-port="1" to-layer="44" to-port="0" />
		<edge from-layer="43" from-port="0" to-layer="44" to-port="1" />
		<edge from-layer="44" from-port="2" to-layer="55" to-port="0" />
		<edge from-layer="44" from-port="2" to-layer="48" to-port="0" />
		<edge from-layer="45" from-port="0" to-layer="47" to-port="0" />
		<edge from-layer="45" from-port="0" to-layer="54" to-port="0" />
		<edge from-layer="46" from-port="0" to-layer="52" to-port="0" />
		<edge from-layer="46" from-port="0" to-layer="53" to-port="0" />
		<edge from-layer="47" from-port="1" to-layer="53" to-port="1" />
		<edge from-layer="48" from-port="1" to-layer="49" to-port="0" />
		<edge from-layer="49" from-port="1" to-layer="51" to-port="0" />
		<edge from-layer="50" from-port="0" to-layer="51" to-port="1" />
		<edge from-layer="51" from-port="2" to-layer="52" to-port="1" />
		<edge from-layer="52" from-port="2" to-layer="53" to-port="2" />
		<edge from-layer="53" from-port="3" to-layer="54" to-port="1" />
		<edge from-layer="54" from-port="2" to-layer="55" to-port="1" />
		<edge from-layer="55" from-port="2" to-layer="56" to-port="0" />
		<edge from-layer="56" from-port="2" to-layer="57" to-port="0" />
		<edge from-layer="57" from-port="1" to-layer="59" to-port="0" />
		<edge from-layer="57" from-port="1" to-layer="86" to-port="0" />
		<edge from-layer="58" from-port="0" to-layer="59" to-port="1" />
		<edge from-layer="59" from-port="2" to-layer="70" to-port="0" />
		<edge from-layer="59" from-port="2" to-layer="63" to-port="0" />
		<edge from-layer="60" from-port="0" to-layer="62" to-port="0" />
		<edge from-layer="60" from-port="0" to-layer="69" to-port="0" />
		<edge from-layer="61" from-port="0" to-layer="67" to-port="0" />
		<edge from-layer="61" from-port="0" to-layer="68" to-port="0" />
		<edge from-layer="62" from-port="1" to-layer="68" to-port="1" />
		<edge from-layer="63" from-port="1" to-layer="64" to-port="0" />
		<edge from-layer="64" from-port="1" to-layer="66" to-port="0" />
		<edge from-layer="65" from-port="0" to-layer="66" to-port="1" />
		<edge from-layer="66" from-port="2" to-layer="67" to-port="1" />
		<edge from-layer="67" from-port="2" to-layer="68" to-port="2" />
		<edge from-layer="68" from-port="3" to-layer="69" to-port="1" />
		<edge from-layer="69" from-port="2" to-layer="70" to-port="1" />
		<edge from-layer="70" from-port="2" to-layer="71" to-port="0" />
		<edge from-layer="71" from-port="1" to-layer="73" to-port="0" />
		<edge from-layer="72" from-port="0" to-layer="73" to-port="1" />
		<edge from-layer="73" from-port="2" to-layer="84" to-port="0" />
		<edge from-layer="73" from-port="2" to-layer="77" to-port="0" />
		<edge from-layer="74" from-port="0" to-layer="83" to-port="0" />
		<edge from-layer="74" from-port="0" to-layer="76" to-port="0" />
		<edge from-layer="75" from-port="0" to-layer="81" to-port="0" />
		<edge from-layer="75" from-port="0" to-layer="82" to-port="0" />
		<edge from-layer="76" from-port="1" to-layer="82" to-port="1" />
		<edge from-layer="77" from-port="1" to-layer="78" to-port="0" />
		<edge from-layer="78" from-port="1" to-layer="80" to-port="0" />
		<edge from-layer="79" from-port="0" to-layer="80" to-port="1" />
		<edge from-layer="80" from-port="2" to-layer="81" to-port="1" />
		<edge from-layer="81" from-port="2" to-layer="82" to-port="2" />
		<edge from-layer="82" from-port="3" to-layer="83" to-port="1" />
		<edge from-layer="83" from-port="2" to-layer="84" to-port="1" />
		<edge from-layer="84" from-port="2" to-layer="98" to-port="0" />
		<edge from-layer="85" from-port="0" to-layer="86" to-port="1" />
		<edge from-layer="86" from-port="2" to-layer="90" to-port="0" />
		<edge from-layer="86" from-port="2" to-layer="97" to-port="0" />
		<edge from-layer="87" from-port="0" to-layer="89" to-port="0" />
		<edge from-layer="87" from-port="0" to-layer="96" to-port="0" />
		<edge from-layer="88" from-port="0" to-layer="94" to-port="0" />
		<edge from-layer="88" from-port="0" to-layer="95" to-port="0" />
		<edge from-layer="89" from-port="1" to-layer="95" to-port="1" />
		<edge from-layer="90" from-port="1" to-layer="91" to-port="0" />
		<edge from-layer="91" from-port="1" to-layer="93" to-port="0" />
		<edge from-layer="92" from-port="0" to-layer="93" to-port="1" />
		<edge from-layer="93" from-port="2" to-layer="94" to-port="1" />
		<edge from-layer="94" from-port="2" to-layer="95" to-port="2" />
		<edge from-layer="95" from-port="3" to-layer="96" to-port="1" />
		<edge from-layer="96" from-port="2" to-layer="97" to-port="1" />
		<edge from-layer="97" from-port="2" to-layer="98" to-port="1" />
		<edge from-layer="98" from-port="2" to-layer="99" to-port="0" />
		<edge from-layer="99" from-port="1" to-layer="101" to-port="0" />
		<edge from-layer="99" from-port="1" to-layer="128" to-port="0" />
		<edge from-layer="100" from-port="0" to-layer="101" to-port="1" />
		<edge from-layer="101" from-port="2" to-layer="105" to-port="0" />
		<edge from-layer="101" from-port="2" to-layer="112" to-port="0" />
		<edge from-layer="102" from-port="0" to-layer="104" to-port="0" />
		<edge from-layer="102" from-port="0" to-layer="111" to-port="0" />
		<edge from-layer="103" from-port="0" to-layer="109" to-port="0" />
		<edge from-layer="103" from-port="0" to-layer="110" to-port="0" />
		<edge from-layer="104" from-port="1" to-layer="110" to-port="1" />
		<edge from-layer="105" from-port="1" to-layer="106" to-port="0" />
		<edge from-layer="106" from-port="1" to-layer="108" to-port="0" />
		<edge from-layer="107" from-port="0" to-layer="108" to-port="1" />
		<edge from-layer="108" from-port="2" to-layer="109" to-port="1" />
		<edge from-layer="109" from-port="2" to-layer="110" to-port="2" />
		<edge from-layer="110" from-port="3" to-layer="111" to-port="1" />
		<edge from-layer="111" from-port="2" to-layer="112" to-port="1" />
		<edge from-layer="112" from-port="2" to-layer="113" to-port="0" />
		<edge from-layer="113" from-port="1" to-layer="115" to-port="0" />
		<edge from-layer="114" from-port="0" to-layer="115" to-port="1" />
		<edge from-layer="115" from-port="2" to-layer="119" to-port="0" />
		<edge from-layer="115" from-port="2" to-layer="126" to-port="0" />
		<edge from-layer="116" from-port="0" to-layer="125" to-port="0" />
		<edge from-layer="116" from-port="0" to-layer="118" to-port="0" />
		<edge from-layer="117" from-port="0" to-layer="123" to-port="0" />
		<edge from-layer="117" from-port="0" to-layer="124" to-port="0" />
		<edge from-layer="118" from-port="1" to-layer="124" to-port="1" />
		<edge from-layer="119" from-port="1" to-layer="120" to-port="0" />
		<edge from-layer="120" from-port="1" to-layer="122" to-port="0" />
		<edge from-layer="121" from-port="0" to-layer="122" to-port="1" />
		<edge from-layer="122" from-port="2" to-layer="123" to-port="1" />
		<edge from-layer="123" from-port="2" to-layer="124" to-port="2" />
		<edge from-layer="124" from-port="3" to-layer="125" to-port="1" />
		<edge from-layer="125" from-port="2" to-layer="126" to-port="1" />
		<edge from-layer="126" from-port="2" to-layer="140" to-port="0" />
		<edge from-layer="127" from-port="0" to-layer="128" to-port="1" />
		<edge from-layer="128" from-port="2" to-layer="132" to-port="0" />
		<edge from-layer="128" from-port="2" to-layer="139" to-port="0" />
		<edge from-layer="129" from-port="0" to-layer="131" to-port="0" />
		<edge from-layer="129" from-port="0" to-layer="138" to-port="0" />
		<edge from-layer="130" from-port="0" to-layer="136" to-port="0" />
		<edge from-layer="130" from-port="0" to-layer="137" to-port="0" />
		<edge from-layer="131" from-port="1" to-layer="137" to-port="1" />
		<edge from-layer="132" from-port="1" to-layer="133" to-port="0" />
		<edge from-layer="133" from-port="1" to-layer="135" to-port="0" />
		<edge from-layer="134" from-port="0" to-layer="135" to-port="1" />
		<edge from-layer="135" from-port="2" to-layer="136" to-port="1" />
		<edge from-layer="136" from-port="2" to-layer="137" to-port="2" />
		<edge from-layer="137" from-port="3" to-layer="138" to-port="1" />
		<edge from-layer="138" from-port="2" to-layer="139" to-port="1" />
		<edge from-layer="139" from-port="2" to-layer="140" to-port="1" />
		<edge from-layer="140" from-port="2" to-layer="141" to-port="0" />
		<edge from-layer="141" from-port="1" to-layer="170" to-port="0" />
		<edge from-layer="141" from-port="1" to-layer="338" to-port="1" />
		<edge from-layer="141" from-port="1" to-layer="143" to-port="0" />
		<edge from-layer="142" from-port="0" to-layer="143" to-port="1" />
		<edge from-layer="143" from-port="2" to-layer="147" to-port="0" />
		<edge from-layer="143" from-port="2" to-layer="154" to-port="0" />
		<edge from-layer="144" from-port="0" to-layer="153" to-port="0" />
		<edge from-layer="144" from-port="0" to-layer="146" to-port="0" />
		<edge from-layer="145" from-port="0" to-layer="151" to-port="0" />
		<edge from-layer="145" from-port="0" to-layer="152" to-port="0" />
		<edge from-layer="146" from-port="1" to-layer="152" to-port="1" />
		<edge from-layer="147" from-port="1" to-layer="148" to-port="0" />
		<edge from-layer="148" from-port="1" to-layer="150" to-port="0" />
		<edge from-layer="149" from-port="0" to-layer="150" to-port="1" />
		<edge from-layer="150" from-port="2" to-layer="151" to-port="1" />
		<edge from-layer="151" from-port="2" to-layer="152" to-port="2" />
		<edge from-layer="152" from-port="3" to-layer="153" to-port="1" />
		<edge from-layer="153" from-port="2" to-layer="154" to-port="1" />
		<edge from-layer="154" from-port="2" to-layer="155" to-port="0" />
		<edge from-layer="155" from-port="1" to-layer="157" to-port="0" />
		<edge from-layer="156" from-port="0" to-layer="157" to-port="1" />
		<edge from-layer="157" from-port="2" to-layer="161" to-port="0" />
		<edge from-layer="157" from-port="2" to-layer="168" to-port="0" />
		<edge from-layer="158" from-port="0" to-layer="160" to-port="0" />
		<edge from-layer="158" from-port="0" to-layer="167" to-port="0" />
		<edge from-layer="159" from-port="0" to-layer="165" to-port="0" />
		<edge from-layer="159" from-port="0" to-layer="166" to-port="0" />
		<edge from-layer="160" from-port="1" to-layer="166" to-port="1" />
		<edge from-layer="161" from-port="1" to-layer="162" to-port="0" />
		<edge from-layer="162" from-port="1" to-layer="164" to-port="0" />
		<edge from-layer="163" from-port="0" to-layer="164" to-port="1" />
		<edge from-layer="164" from-port="2" to-layer="165" to-port="1" />
		<edge from-layer="165" from-port="2" to-layer="166" to-port="2" />
		<edge from-layer="166" from-port="3" to-layer="167" to-port="1" />
		<edge from-layer="167" from-port="2" to-layer="168" to-port="1" />
		<edge from-layer="168" from-port="2" to-layer="182" to-port="0" />
		<edge from-layer="169" from-port="0" to-layer="170" to-port="1" />
		<edge from-layer="170" from-port="2" to-layer="181" to-port="0" />
		<edge from-layer="170" from-port="2" to-layer="174" to-port="0" />
		<edge from-layer="171" from-port="0" to-layer="173" to-port="0" />
		<edge from-layer="171" from-port="0" to-layer="180" to-port="0" />
		<edge from-layer="172" from-port="0" to-layer="178" to-port="0" />
		<edge from-layer="172" from-port="0" to-layer="179" to-port="0" />
		<edge from-layer="173" from-port="1" to-layer="179" to-port="1" />
		<edge from-layer="174" from-port="1" to-layer="175" to-port="0" />
		<edge from-layer="175" from-port="1" to-layer="177" to-port="0" />
		<edge from-layer="176" from-port="0" to-layer="177" to-port="1" />
		<edge from-layer="177" from-port="2" to-layer="178" to-port="1" />
		<edge from-layer="178" from-port="2" to-layer="179" to-port="2" />
		<edge from-layer="179" from-port="3" to-layer="180" to-port="1" />
		<edge from-layer="180" from-port="2" to-layer="181" to-port="1" />
		<edge from-layer="181" from-port="2" to-layer="182" to-port="1" />
		<edge from-layer="182" from-port="2" to-layer="183" to-port="0" />
		<edge from-layer="183" from-port="1" to-layer="185" to-port="0" />
		<edge from-layer="183" from-port="1" to-layer="212" to-port="0" />
		<edge from-layer="183" from-port="1" to-layer="304" to-port="1" />
		<edge from-layer="184" from-port="0" to-layer="185" to-port="1" />
		<edge from-layer="185" from-port="2" to-layer="189" to-port="0" />
		<edge from-layer="185" from-port="2" to-layer="196" to-port="0" />
		<edge from-layer="186" from-port="0" to-layer="188" to-port="0" />
		<edge from-layer="186" from-port="0" to-layer="195" to-port="0" />
		<edge from-layer="187" from-port="0" to-layer="194" to-port="0" />
		<edge from-layer="187" from-port="0" to-layer="193" to-port="0" />
		<edge from-layer="188" from-port="1" to-layer="194" to-port="1" />
		<edge from-layer="189" from-port="1" to-layer="190" to-port="0" />
		<edge from-layer="190" from-port="1" to-layer="192" to-port="0" />
		<edge from-layer="191" from-port="0" to-layer="192" to-port="1" />
		<edge from-layer="192" from-port="2" to-layer="193" to-port="1" />
		<edge from-layer="193" from-port="2" to-layer="194" to-port="2" />
		<edge from-layer="194" from-port="3" to-layer="195" to-port="1" />
		<edge from-layer="195" from-port="2" to-layer="196" to-port="1" />
		<edge from-layer="196" from-port="2" to-layer="197" to-port="0" />
		<edge from-layer="197" from-port="1" to-layer="199" to-port="0" />
		<edge from-layer="198" from-port="0" to-layer="199" to-port="1" />
		<edge from-layer="199" from-port="2" to-layer="203" to-port="0" />
		<edge from-layer="199" from-port="2" to-layer="210" to-port="0" />
		<edge from-layer="200" from-port="0" to-layer="209" to-port="0" />
		<edge from-layer="200" from-port="0" to-layer="202" to-port="0" />
		<edge from-layer="201" from-port="0" to-layer="208" to-port="0" />
		<edge from-layer="201" from-port="0" to-layer="207" to-port="0" />
		<edge from-layer="202" from-port="1" to-layer="208" to-port="1" />
		<edge from-layer="203" from-port="1" to-layer="204" to-port="0" />
		<edge from-layer="204" from-port="1" to-layer="206" to-port="0" />
		<edge from-layer="205" from-port="0" to-layer="206" to-port="1" />
		<edge from-layer="206" from-port="2" to-layer="207" to-port="1" />
		<edge from-layer="207" from-port="2" to-layer="208" to-port="2" />
		<edge from-layer="208" from-port="3" to-layer="209" to-port="1" />
		<edge from-layer="209" from-port="2" to-layer="210" to-port="1" />
		<edge from-layer="210" from-port="2" to-layer="224" to-port="0" />
		<edge from-layer="211" from-port="0" to-layer="212" to-port="1" />
		<edge from-layer="212" from-port="2" to-layer="216" to-port="0" />
		<edge from-layer="212" from-port="2" to-layer="223" to-port="0" />
		<edge from-layer="213" from-port="0" to-layer="222" to-port="0" />
		<edge from-layer="213" from-port="0" to-layer="215" to-port="0" />
		<edge from-layer="214" from-port="0" to-layer="220" to-port="0" />
		<edge from-layer="214" from-port="0" to-layer="221" to-port="0" />
		<edge from-layer="215" from-port="1" to-layer="221" to-port="1" />
		<edge from-layer="216" from-port="1" to-layer="217" to-port="0" />
		<edge from-layer="217" from-port="1" to-layer="219" to-port="0" />
		<edge from-layer="218" from-port="0" to-layer="219" to-port="1" />
		<edge from-layer="219" from-port="2" to-layer="220" to-port="1" />
		<edge from-layer="220" from-port="2" to-layer="221" to-port="2" />
		<edge from-layer="221" from-port="3" to-layer="222" to-port="1" />
		<edge from-layer="222" from-port="2" to-layer="223" to-port="1" />
		<edge from-layer="223" from-port="2" to-layer="224" to-port="1" />
		<edge from-layer="224" from-port="2" to-layer="225" to-port="0" />
		<edge from-layer="225" from-port="1" to-layer="227" to-port="0" />
		<edge from-layer="225" from-port="1" to-layer="270" to-port="1" />
		<edge from-layer="225" from-port="1" to-layer="254" to-port="0" />
		<edge from-layer="226" from-port="0" to-layer="227" to-port="1" />
		<edge from-layer="227" from-port="2" to-layer="231" to-port="0" />
		<edge from-layer="227" from-port="2" to-layer="238" to-port="0" />
		<edge from-layer="228" from-port="0" to-layer="230" to-port="0" />
		<edge from-layer="228" from-port="0" to-layer="237" to-port="0" />
		<edge from-layer="229" from-port="0" to-layer="235" to-port="0" />
		<edge from-layer="229" from-port="0" to-layer="236" to-port="0" />
		<edge from-layer="230" from-port="1" to-layer="236" to-port="1" />
		<edge from-layer="231" from-port="1" to-layer="232" to-port="0" />
		<edge from-layer="232" from-port="1" to-layer="234" to-port="0" />
		<edge from-layer="233" from-port="0" to-layer="234" to-port="1" />
		<edge from-layer="234" from-port="2" to-layer="235" to-port="1" />
		<edge from-layer="235" from-port="2" to-layer="236" to-port="2" />
		<edge from-layer="236" from-port="3" to-layer="237" to-port="1" />
		<edge from-layer="237" from-port="2" to-layer="238" to-port="1" />
		<edge from-layer="238" from-port="2" to-layer="239" to-port="0" />
		<edge from-layer="239" from-port="1" to-layer="241" to-port="0" />
		<edge from-layer="240" from-port="0" to-layer="241" to-port="1" />
		<edge from-layer="241" from-port="2" to-layer="252" to-port="0" />
		<edge from-layer="241" from-port="2" to-layer="245" to-port="0" />
		<edge from-layer="242" from-port="0" to-layer="251" to-port="0" />
		<edge from-layer="242" from-port="0" to-layer="244" to-port="0" />
		<edge from-layer="243" from-port="0" to-layer="250" to-port="0" />
		<edge from-layer="243" from-port="0" to-layer="249" to-port="0" />
		<edge from-layer="244" from-port="1" to-layer="250" to-port="1" />
		<edge from-layer="245" from-port="1" to-layer="246" to-port="0" />
		<edge from-layer="246" from-port="1" to-layer="248" to-port="0" />
		<edge from-layer="247" from-port="0" to-layer="248" to-port="1" />
		<edge from-layer="248" from-port="2" to-layer="249" to-port="1" />
		<edge from-layer="249" from-port="2" to-layer="250" to-port="2" />
		<edge from-layer="250" from-port="3" to-layer="251" to-port="1" />
		<edge from-layer="251" from-port="2" to-layer="252" to-port="1" />
		<edge from-layer="252" from-port="2" to-layer="266" to-port="0" />
		<edge from-layer="253" from-port="0" to-layer="254" to-port="1" />
		<edge from-layer="254" from-port="2" to-layer="258" to-port="0" />
		<edge from-layer="254" from-port="2" to-layer="265" to-port="0" />
		<edge from-layer="255" from-port="0" to-layer="264" to-port="0" />
		<edge from-layer="255" from-port="0" to-layer="257" to-port="0" />
		<edge from-layer="256" from-port="0" to-layer="262" to-port="0" />
		<edge from-layer="256" from-port="0" to-layer="263" to-port="0" />
		<edge from-layer="257" from-port="1" to-layer="263" to-port="1" />
		<edge from-layer="258" from-port="1" to-layer="259" to-port="0" />
		<edge from-layer="259" from-port="1" to-layer="261" to-port="0" />
		<edge from-layer="260" from-port="0" to-layer="261" to-port="1" />
		<edge from-layer="261" from-port="2" to-layer="262" to-port="1" />
		<edge from-layer="262" from-port="2" to-layer="263" to-port="2" />
		<edge from-layer="263" from-port="3" to-layer="264" to-port="1" />
		<edge from-layer="264" from-port="2" to-layer="265" to-port="1" />
		<edge from-layer="265" from-port="2" to-layer="266" to-port="1" />
		<edge from-layer="266" from-port="2" to-layer="267" to-port="0" />
		<edge from-layer="267" from-port="1" to-layer="269" to-port="0" />
		<edge from-layer="268" from-port="0" to-layer="269" to-port="1" />
		<edge from-layer="269" from-port="2" to-layer="270" to-port="0" />
		<edge from-layer="270" from-port="2" to-layer="272" to-port="0" />
		<edge from-layer="271" from-port="0" to-layer="272" to-port="1" />
		<edge from-layer="272" from-port="2" to-layer="300" to-port="1" />
		<edge from-layer="272" from-port="2" to-layer="274" to-port="0" />
		<edge from-layer="273" from-port="0" to-layer="274" to-port="1" />
		<edge from-layer="274" from-port="2" to-layer="278" to-port="0" />
		<edge from-layer="274" from-port="2" to-layer="285" to-port="0" />
		<edge from-layer="275" from-port="0" to-layer="277" to-port="0" />
		<edge from-layer="275" from-port="0" to-layer="284" to-port="0" />
		<edge from-layer="276" from-port="0" to-layer="282" to-port="0" />
		<edge from-layer="276" from-port="0" to-layer="283" to-port="0" />
		<edge from-layer="277" from-port="1" to-layer="283" to-port="1" />
		<edge from-layer="278" from-port="1" to-layer="279" to-port="0" />
		<edge from-layer="279" from-port="1" to-layer="281" to-port="0" />
		<edge from-layer="280" from-port="0" to-layer="281" to-port="1" />
		<edge from-layer="281" from-port="2" to-layer="282" to-port="1" />
		<edge from-layer="282" from-port="2" to-layer="283" to-port="2" />
		<edge from-layer="283" from-port="3" to-layer="284" to-port="1" />
		<edge from-layer="284" from-port="2" to-layer="285" to-port="1" />
		<edge from-layer="285" from-port="2" to-layer="286" to-port="0" />
		<edge from-layer="286" from-port="1" to-layer="288" to-port="0" />
		<edge from-layer="287" from-port="0" to-layer="288" to-port="1" />
		<edge from-layer="288" from-port="2" to-layer="292" to-port="0" />
		<edge from-layer="288" from-port="2" to-layer="299" to-port="0" />
		<edge from-layer="289" from-port="0" to-layer="291" to-port="0" />
		<edge from-layer="289" from-port="0" to-layer="298" to-port="0" />
		<edge from-layer="290" from-port="0" to-layer="297" to-port="0" />
		<edge from-layer="290" from-port="0" to-layer="296" to-port="0" />
		<edge from-layer="291" from-port="1" to-layer="297" to-port="1" />
		<edge from-layer="292" from-port="1" to-layer="293" to-port="0" />
		<edge from-layer="293" from-port="1" to-layer="295" to-port="0" />
		<edge from-layer="294" from-port="0" to-layer="295" to-port="1" />
		<edge from-layer="295" from-port="2" to-layer="296" to-port="1" />
		<edge from-layer="296" from-port="2" to-layer="297" to-port="2" />
		<edge from-layer="297" from-port="3" to-layer="298" to-port="1" />
		<edge from-layer="298" from-port="2" to-layer="299" to-port="1" />
		<edge from-layer="299" from-port="2" to-layer="300" to-port="0" />
		<edge from-layer="300" from-port="2" to-layer="301" to-port="0" />
		<edge from-layer="301" from-port="1" to-layer="303" to-port="0" />
		<edge from-layer="302" from-port="0" to-layer="303" to-port="1" />
		<edge from-layer="303" from-port="2" to-layer="304" to-port="0" />
		<edge from-layer="304" from-port="2" to-layer="306" to-port="0" />
		<edge from-layer="305" from-port="0" to-layer="306" to-port="1" />
		<edge from-layer="306" from-port="2" to-layer="308" to-port="0" />
		<edge from-layer="306" from-port="2" to-layer="334" to-port="1" />
		<edge from-layer="307" from-port="0" to-layer="308" to-port="1" />
		<edge from-layer="308" from-port="2" to-layer="312" to-port="0" />
		<edge from-layer="308" from-port="2" to-layer="319" to-port="0" />
		<edge from-layer="309" from-port="0" to-layer="311" to-port="0" />
		<edge from-layer="309" from-port="0" to-layer="318" to-port="0" />
		<edge from-layer="310" from-port="0" to-layer="316" to-port="0" />
		<edge from-layer="310" from-port="0" to-layer="317" to-port="0" />
		<edge from-layer="311" from-port="1" to-layer="317" to-port="1" />
		<edge from-layer="312" from-port="1" to-layer="313" to-port="0" />
		<edge from-layer="313" from-port="1" to-layer="315" to-port="0" />
		<edge from-layer="314" from-port="0" to-layer="315" to-port="1" />
		<edge from-layer="315" from-port="2" to-layer="316" to-port="1" />
		<edge from-layer="316" from-port="2" to-layer="317" to-port="2" />
		<edge from-layer="317" from-port="3" to-layer="318" to-port="1" />
		<edge from-layer="318" from-port="2" to-layer="319" to-port="1" />
		<edge from-layer="319" from-port="2" to-layer="320" to-port="0" />
		<edge from-layer="320" from-port="1" to-layer="322" to-port="0" />
		<edge from-layer="321" from-port="0" to-layer="322" to-port="1" />
		<edge from-layer="322" from-port="2" to-layer="326" to-port="0" />
		<edge from-layer="322" from-port="2" to-layer="333" to-port="0" />
		<edge from-layer="323" from-port="0" to-layer="332" to-port="0" />
		<edge from-layer="323" from-port="0" to-layer="325" to-port="0" />
		<edge from-layer="324" from-port="0" to-layer="330" to-port="0" />
		<edge from-layer="324" from-port="0" to-layer="331" to-port="0" />
		<edge from-layer="325" from-port="1" to-layer="331" to-port="1" />
		<edge from-layer="326" from-port="1" to-layer="327" to-port="0" />
		<edge from-layer="327" from-port="1" to-layer="329" to-port="0" />
		<edge from-layer="328" from-port="0" to-layer="329" to-port="1" />
		<edge from-layer="329" from-port="2" to-layer="330" to-port="1" />
		<edge from-layer="330" from-port="2" to-layer="331" to-port="2" />
		<edge from-layer="331" from-port="3" to-layer="332" to-port="1" />
		<edge from-layer="332" from-port="2" to-layer="333" to-port="1" />
		<edge from-layer="333" from-port="2" to-layer="334" to-port="0" />
		<edge from-layer="334" from-port="2" to-layer="335" to-port="0" />
		<edge from-layer="335" from-port="1" to-layer="337" to-port="0" />
		<edge from-layer="336" from-port="0" to-layer="337" to-port="1" />
		<edge from-layer="337" from-port="2" to-layer="338" to-port="0" />
		<edge from-layer="338" from-port="2" to-layer="340" to-port="0" />
		<edge from-layer="339" from-port="0" to-layer="340" to-port="1" />
		<edge from-layer="340" from-port="2" to-layer="368" to-port="1" />
		<edge from-layer="340" from-port="2" to-layer="342" to-port="0" />
		<edge from-layer="341" from-port="0" to-layer="342" to-port="1" />
		<edge from-layer="342" from-port="2" to-layer="346" to-port="0" />
		<edge from-layer="342" from-port="2" to-layer="353" to-port="0" />
		<edge from-layer="343" from-port="0" to-layer="345" to-port="0" />
		<edge from-layer="343" from-port="0" to-layer="352" to-port="0" />
		<edge from-layer="344" from-port="0" to-layer="350" to-port="0" />
		<edge from-layer="344" from-port="0" to-layer="351" to-port="0" />
		<edge from-layer="345" from-port="1" to-layer="351" to-port="1" />
		<edge from-layer="346" from-port="1" to-layer="347" to-port="0" />
		<edge from-layer="347" from-port="1" to-layer="349" to-port="0" />
		<edge from-layer="348" from-port="0" to-layer="349" to-port="1" />
		<edge from-layer="349" from-port="2" to-layer="350" to-port="1" />
		<edge from-layer="350" from-port="2" to-layer="351" to-port="2" />
		<edge from-layer="351" from-port="3" to-layer="352" to-port="1" />
		<edge from-layer="352" from-port="2" to-layer="353" to-port="1" />
		<edge from-layer="353" from-port="2" to-layer="354" to-port="0" />
		<edge from-layer="354" from-port="1" to-layer="356" to-port="0" />
		<edge from-layer="355" from-port="0" to-layer="356" to-port="1" />
		<edge from-layer="356" from-port="2" to-layer="360" to-port="0" />
		<edge from-layer="356" from-port="2" to-layer="367" to-port="0" />
		<edge from-layer="357" from-port="0" to-layer="359" to-port="0" />
		<edge from-layer="357" from-port="0" to-layer="366" to-port="0" />
		<edge from-layer="358" from-port="0" to-layer="364" to-port="0" />
		<edge from-layer="358" from-port="0" to-layer="365" to-port="0" />
		<edge from-layer="359" from-port="1" to-layer="365" to-port="1" />
		<edge from-layer="360" from-port="1" to-layer="361" to-port="0" />
		<edge from-layer="361" from-port="1" to-layer="363" to-port="0" />
		<edge from-layer="362" from-port="0" to-layer="363" to-port="1" />
		<edge from-layer="363" from-port="2" to-layer="364" to-port="1" />
		<edge from-layer="364" from-port="2" to-layer="365" to-port="2" />
		<edge from-layer="365" from-port="3" to-layer="366" to-port="1" />
		<edge from-layer="366" from-port="2" to-layer="367" to-port="1" />
		<edge from-layer="367" from-port="2" to-layer="368" to-port="0" />
		<edge from-layer="368" from-port="2" to-layer="369" to-port="0" />
		<edge from-layer="369" from-port="1" to-layer="371" to-port="0" />
		<edge from-layer="370" from-port="0" to-layer="371" to-port="1" />
		<edge from-layer="371" from-port="2" to-layer="401" to-port="0" />
		<edge from-layer="371" from-port="2" to-layer="387" to-port="0" />
		<edge from-layer="371" from-port="2" to-layer="372" to-port="0" />
		<edge from-layer="372" from-port="1" to-layer="375" to-port="0" />
		<edge from-layer="373" from-port="0" to-layer="387" to-port="4" />
		<edge from-layer="373" from-port="0" to-layer="401" to-port="4" />
		<edge from-layer="373" from-port="0" to-layer="375" to-port="1" />
		<edge from-layer="374" from-port="0" to-layer="375" to-port="2" />
		<edge from-layer="375" from-port="3" to-layer="377" to-port="0" />
		<edge from-layer="376" from-port="0" to-layer="377" to-port="1" />
		<edge from-layer="377" from-port="2" to-layer="379" to-port="0" />
		<edge from-layer="378" from-port="0" to-layer="379" to-port="1" />
		<edge from-layer="379" from-port="2" to-layer="381" to-port="0" />
		<edge from-layer="379" from-port="2" to-layer="383" to-port="0" />
		<edge from-layer="380" from-port="0" to-layer="381" to-port="1" />
		<edge from-layer="381" from-port="2" to-layer="385" to-port="0" />
		<edge from-layer="381" from-port="2" to-layer="401" to-port="2" />
		<edge from-layer="381" from-port="2" to-layer="387" to-port="1" />
		<edge from-layer="382" from-port="0" to-layer="383" to-port="1" />
		<edge from-layer="383" from-port="2" to-layer="387" to-port="2" />
		<edge from-layer="384" from-port="0" to-layer="386" to-port="0" />
		<edge from-layer="385" from-port="1" to-layer="386" to-port="1" />
		<edge from-layer="386" from-port="2" to-layer="387" to-port="3" />
		<edge from-layer="387" from-port="5" to-layer="389" to-port="0" />
		<edge from-layer="388" from-port="0" to-layer="389" to-port="1" />
		<edge from-layer="389" from-port="2" to-layer="391" to-port="0" />
		<edge from-layer="390" from-port="0" to-layer="391" to-port="1" />
		<edge from-layer="391" from-port="2" to-layer="1631" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="483" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1183" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1043" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1323" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1071" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1099" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="427" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1351" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1127" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1715" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1379" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1687" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1659" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1015" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1407" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1603" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="455" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1435" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1575" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1155" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1547" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1463" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1519" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1491" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="791" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="539" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="567" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="595" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="623" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="651" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="396" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="679" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="707" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="735" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="511" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="763" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="819" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1211" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="847" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="875" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1239" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="903" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="931" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="959" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1267" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="987" to-port="0" />
		<edge from-layer="391" from-port="2" to-layer="1295" to-port="0" />
		<edge from-layer="392" from-port="0" to-layer="396" to-port="1" />
		<edge from-layer="393" from-port="0" to-layer="396" to-port="2" />
		<edge from-layer="394" from-port="0" to-layer="396" to-port="3" />
		<edge from-layer="395" from-port="0" to-layer="396" to-port="4" />
		<edge from-layer="396" from-port="5" to-layer="411" to-port="0" />
		<edge from-layer="397" from-port="0" to-layer="399" to-port="0" />
		<edge from-layer="397" from-port="0" to-layer="401" to-port="1" />
		<edge from-layer="398" from-port="0" to-layer="400" to-port="0" />
		<edge from-layer="399" from-port="1" to-layer="400" to-port="1" />
		<edge from-layer="400" from-port="2" to-layer="401" to-port="3" />
		<edge from-layer="401" from-port="5" to-layer="403" to-port="0" />
		<edge from-layer="402" from-port="0" to-layer="403" to-port="1" />
		<edge from-layer="403" from-port="2" to-layer="405" to-port="0" />
		<edge from-layer="404" from-port="0" to-layer="405" to-port="1" />
		<edge from-layer="405" from-port="2" to-layer="1222" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="970" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="809" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1194" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="977" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1257" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="830" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="837" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="949" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="914" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="858" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="942" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="865" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1229" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1250" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="886" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="893" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="921" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="669" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="550" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="557" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="578" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="585" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="606" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="613" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="634" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="641" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="662" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="802" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="690" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="697" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="718" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="725" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="746" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="753" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="774" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="781" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1425" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1677" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1670" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1173" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1649" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1145" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1642" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1397" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1621" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1614" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1418" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1593" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1390" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1586" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1446" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1565" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1453" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1558" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1166" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1537" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1530" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1474" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1509" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1502" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1082" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1278" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="998" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1005" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1285" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1026" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1306" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1033" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1313" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1054" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1061" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1334" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1481" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1089" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1341" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1201" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1110" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1117" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1362" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1726" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1369" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1138" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1705" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="1698" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="522" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="473" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="417" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="501" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="438" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="466" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="494" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="410" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="445" to-port="0" />
		<edge from-layer="405" from-port="2" to-layer="529" to-port="0" />
		<edge from-layer="406" from-port="0" to-layer="410" to-port="1" />
		<edge from-layer="407" from-port="0" to-layer="410" to-port="2" />
		<edge from-layer="408" from-port="0" to-layer="410" to-port="3" />
		<edge from-layer="409" from-port="0" to-layer="410" to-port="4" />
		<edge from-layer="410" from-port="5" to-layer="411" to-port="1" />
		<edge from-layer="411" from-port="2" to-layer="412" to-port="0" />
		<edge from-layer="412" from-port="1" to-layer="1729" to-port="0" />
		<edge from-layer="413" from-port="0" to-layer="417" to-port="1" />
		<edge from-layer="414" from-port="0" to-layer="417" to-port="2" />
		<edge from-layer="415" from-port="0" to-layer="417" to-port="3" />
		<edge from-layer="416" from-port="0" to-layer="417" to-port="4" />
		<edge from-layer="417" from-port="5" to-layer="422" to-port="0" />
		<edge from-layer="418" from-port="0" to-layer="422" to-port="1" />
		<edge from-layer="419" from-port="0" to-layer="422" to-port="2" />
		<edge from-layer="420" from-port="0" to-layer="422" to-port="3" />
		<edge from-layer="421" from-port="0" to-layer="422" to-port="4" />
		<edge from-layer="422" from-port="5" to-layer="433" to-port="0" />
		<edge from-layer="423" from-port="0" to-layer="427" to-port="1" />
		<edge from-layer="424" from-port="0" to-layer="427" to-port="2" />
		<edge from-layer="425" from-port="0" to-layer="427" to-port="3" />
		<edge from-layer="426" from-port="0" to-layer="427" to-port="4" />
		<edge from-layer="427" from-port="5" to-layer="432" to-port="0" />
		<edge from-layer="428" from-port="0" to-layer="432" to-port="1" />
		<edge from-layer="429" from-port="0" to-layer="432" to-port="2" />
		<edge from-layer="430" from-port="0" to-layer="432" to-port="3" />
		<edge from-layer="431" from-port="0" to-layer="432" to-port="4" />
		<edge from-layer="432" from-port="5" to-layer="433" to-port="1" />
		<edge from-layer="433" from-port="2" to-layer="439" to-port="0" />
		<edge from-layer="434" from-port="0" to-layer="438" to-port="1" />
		<edge from-layer="435" from-port="0" to-layer="438" to-port="2" />
		<edge from-layer="436" from-port="0" to-layer="438" to-port="3" />
		<edge from-layer="437" from-port="0" to-layer="438" to-port="4" />
		<edge from-layer="438" from-port="5" to-layer="439" to-port="1" />
		<edge from-layer="439" from-port="2" to-layer="440" to-port="0" />
		<edge from-layer="440" from-port="1" to-layer="1729" to-port="1" />
		<edge from-layer="441" from-port="0" to-layer="445" to-port="1" />
		<edge from-layer="442" from-port="0" to-layer="445" to-port="2" />
		<edge from-layer="443" from-port="0" to-layer="445" to-port="3" />
		<edge from-layer="444" from-port="0" to-layer="445" to-port="4" />
		<edge from-layer="445" from-port="5" to-layer="450" to-port="0" />
		<edge from-layer="446" from-port="0" to-layer="450" to-port="1" />
		<edge from-layer="447" from-port="0" to-layer="450" to-port="2" />
		<edge from-layer="448" from-port="0" to-layer="450" to-port="3" />
		<edge from-layer="449" from-port="0" to-layer="450" to-port="4" />
		<edge from-layer="450" from-port="5" to-layer="461" to-port="0" />
		<edge from-layer="451" from-port="0" to-layer="455" to-port="1" />
		<edge from-layer="452" from-port="0" to-layer="455" to-port="2" />
		<edge from-layer="453" from-port="0" to-layer="455" to-port="3" />
		<edge from-layer="454" from-port="0" to-layer="455" to-port="4" />
		<edge from-layer="455" from-port="5" to-layer="460" to-port="0" />
		<edge from-layer="456" from-port="0" to-layer="460" to-port="1" />
		<edge from-layer="457" from-port="0" to-layer="460" to-port="2" />
		<edge from-layer="458" from-port="0" to-layer="460" to-port="3" />
		<edge from-layer="459" from-port="0" to-layer="460" to-port="4" />
		<edge from-layer="460" from-port="5" to-layer="461" to-port="1" />
		<edge from-layer="461" from-port="2" to-layer="467" to-port="0" />
		<edge from-layer="462" from-port="0" to-layer="466" to-port="1" />
		<edge from-layer="463" from-port="0" to-layer="466" to-port="2" />
		<edge from-layer="464" from-port="0" to-layer="466" to-port="3" />
		<edge from-layer="465" from-port="0" to-layer="466" to-port="4" />
		<edge from-layer="466" from-port="5" to-layer="467" to-port="1" />
		<edge from-layer="467" from-port="2" to-layer="468" to-port="0" />
		<edge from-layer="468" from-port="1" to-layer="1729" to-port="2" />
		<edge from-layer="469" from-port="0" to-layer="473" to-port="1" />
		<edge from-layer="470" from-port="0" to-layer="473" to-port="2" />
		<edge from-layer="471" from-port="0" to-layer="473" to-port="3" />
		<edge from-layer="472" from-port="0" to-layer="473" to-port="4" />
		<edge from-layer="473" from-port="5" to-layer="478" to-port="0" />
		<edge from-layer="474" from-port="0" to-layer="478" to-port="1" />
		<edge from-layer="475" from-port="0" to-layer="478" to-port="2" />
		<edge from-layer="476" from-port="0" to-layer="478" to-port="3" />
		<edge from-layer="477" from-port="0" to-layer="478" to-port="4" />
		<edge from-layer="478" from-port="5" to-layer="489" to-port="0" />
		<edge from-layer="479" from-port="0" to-layer="483" to-port="1" />
		<edge from-layer="480" from-port="0" to-layer="483" to-port="2" />
		<edge from-layer="481" from-port="0" to-layer="483" to-port="3" />
		<edge from-layer="482" from-port="0" to-layer="483" to-port="4" />
		<edge from-layer="483" from-port="5" to-layer="488" to-port="0" />
		<edge from-layer="484" from-port="0" to-layer="488" to-port="1" />
		<edge from-layer="485" from-port="0" to-layer="488" to-port="2" />
		<edge from-layer="486" from-port="0" to-layer="488" to-port="3" />
		<edge from-layer="487" from-port="0" to-layer="488" to-port="4" />
		<edge from-layer="488" from-port="5" to-layer="489" to-port="1" />
		<edge from-layer="489" from-port="2" to-layer="495" to-port="0" />
		<edge from-layer="490" from-port="0" to-layer="494" to-port="1" />
		<edge from-layer="491" from-port="0" to-layer="494" to-port="2" />
		<edge from-layer="492" from-port="0" to-layer="494" to-port="3" />
		<edge from-layer="493" from-port="0" to-layer="494" to-port="4" />
		<edge from-layer="494" from-port="5" to-layer="495" to-port="1" />
		<edge from-layer="495" from-port="2" to-layer="496" to-port="0" />
		<edge from-layer="496" from-port="1" to-layer="1729" to-port="3" />
		<edge from-layer="497" from-port="0" to-layer="501" to-port="1" />
		<edge from-layer="498" from-port="0" to-layer="501" to-port="2" />
		<edge from-layer="499" from-port="0" to-layer="501" to-port="3" />
		<edge from-layer="500" from-port="0" to-layer="501" to-port="4" />
		<edge from-layer="501" from-port="5" to-layer="506" to-port="0" />
		<edge from-layer="502" from-port="0" to-layer="506" to-port="1" />
		<edge from-layer="503" from-port="0" to-layer="506" to-port="2" />
		<edge from-layer="504" from-port="0" to-layer="506" to-port="3" />
		<edge from-layer="505" from-port="0" to-layer="506" to-port="4" />
		<edge from-layer="506" from-port="5" to-layer="517" to-port="0" />
		<edge from-layer="507" from-port="0" to-layer="511" to-port="1" />
		<edge from-layer="508" from-port="0" to-layer="511" to-port="2" />
		<edge from-layer="509" from-port="0" to-layer="511" to-port="3" />
		<edge from-layer="510" from-port="0" to-layer="511" to-port="4" />
		<edge from-layer="511" from-port="5" to-layer="516" to-port="0" />
		<edge from-layer="512" from-port="0" to-layer="516" to-port="1" />
		<edge from-layer="513" from-port="0" to-layer="516" to-port="2" />
		<edge from-layer="514" from-port="0" to-layer="516" to-port="3" />
		<edge from-layer="515" from-port="0" to-layer="516" to-port="4" />
		<edge from-layer="516" from-port="5" to-layer="517" to-port="1" />
		<edge from-layer="517" from-port="2" to-layer="523" to-port="0" />
		<edge from-layer="518" from-port="0" to-layer="522" to-port="1" />
		<edge from-layer="519" from-port="0" to-layer="522" to-port="2" />
		<edge from-layer="520" from-port="0" to-layer="522" to-port="3" />
		<edge from-layer="521" from-port="0" to-layer="522" to-port="4" />
		<edge from-layer="522" from-port="5" to-layer="523" to-port="1" />
		<edge from-layer="523" from-port="2" to-layer="524" to-port="0" />
		<edge from-layer="524" from-port="1" to-layer="1729" to-port="4" />
		<edge from-layer="525" from-port="0" to-layer="529" to-port="1" />
		<edge from-layer="526" from-port="0" to-layer="529" to-port="2" />
		<edge from-layer="527" from-port="0" to-layer="529" to-port="3" />
		<edge from-layer="528" from-port="0" to-layer="529" to-port="4" />
		<edge from-layer="529" from-port="5" to-layer="534" to-port="0" />
		<edge from-layer="530" from-port="0" to-layer="534" to-port="1" />
		<edge from-layer="531" from-port="0" to-layer="534" to-port="2" />
		<edge from-layer="532" from-port="0" to-layer="534" to-port="3" />
		<edge from-layer="533" from-port="0" to-layer="534" to-port="4" />
		<edge from-layer="534" from-port="5" to-layer="545" to-port="0" />
		<edge from-layer="535" from-port="0" to-layer="539" to-port="1" />
		<edge from-layer="536" from-port="0" to-layer="539" to-port="2" />
		<edge from-layer="537" from-port="0" to-layer="539" to-port="3" />
		<edge from-layer="538" from-port="0" to-layer="539" to-port="4" />
		<edge from-layer="539" from-port="5" to-layer="544" to-port="0" />
		<edge from-layer="540" from-port="0" to-layer="544" to-port="1" />
		<edge from-layer="541" from-port="0" to-layer="544" to-port="2" />
		<edge from-layer="542" from-port="0" to-layer="544" to-port="3" />
		<edge from-layer="543" from-port="0" to-layer="544" to-port="4" />
		<edge from-layer="544" from-port="5" to-layer="545" to-port="1" />
		<edge from-layer="545" from-port="2" to-layer="551" to-port="0" />
		<edge from-layer="546" from-port="0" to-layer="550" to-port="1" />
		<edge from-layer="547" from-port="0" to-layer="550" to-port="2" />
		<edge from-layer="548" from-port="0" to-layer="550" to-port="3" />
		<edge from-layer="549" from-port="0" to-layer="550" to-port="4" />
		<edge from-layer="550" from-port="5" to-layer="551" to-port="1" />
		<edge from-layer="551" from-port="2" to-layer="552" to-port="0" />
		<edge from-layer="552" from-port="1" to-layer="1729" to-port="5" />
		<edge from-layer="553" from-port="0" to-layer="557" to-port="1" />
		<edge from-layer="554" from-port="0" to-layer="557" to-port="2" />
		<edge from-layer="555" from-port="0" to-layer="557" to-port="3" />
		<edge from-layer="556" from-port="0" to-layer="557" to-port="4" />
		<edge from-layer="557" from-port="5" to-layer="562" to-port="0" />
		<edge from-layer="558" from-port="0" to-layer="562" to-port="1" />
		<edge from-layer="559" from-port="0" to-layer="562" to-port="2" />
		<edge from-layer="560" from-port="0" to-layer="562" to-port="3" />
		<edge from-layer="561" from-port="0" to-layer="562" to-port="4" />
		<edge from-layer="562" from-port="5" to-layer="573" to-port="0" />
		<edge from-layer="563" from-port="0" to-layer="567" to-port="1" />
		<edge from-layer="564" from-port="0" to-layer="567" to-port="2" />
		<edge from-layer="565" from-port="0" to-layer="567" to-port="3" />
		<edge from-layer="566" from-port="0" to-layer="567" to-port="4" />
		<edge from-layer="567" from-port="5" to-layer="572" to-port="0" />
		<edge from-layer="568" from-port="0" to-layer="572" to-port="1" />
		<edge from-layer="569" from-port="0" to-layer="572" to-port="2" />
		<edge from-layer="570" from-port="0" to-layer="572" to-port="3" />
		<edge from-layer="571" from-port="0" to-layer="572" to-port="4" />
		<edge from-layer="572" from-port="5" to-layer="573" to-port="1" />
		<edge from-layer="573" from-port="2" to-layer="579" to-port="0" />
		<edge from-layer="574" from-port="0" to-layer="578" to-port="1" />
		<edge from-layer="575" from-port="0" to-layer="578" to-port="2" />
		<edge from-layer="576" from-port="0" to-layer="578" to-port="3" />
		<edge from-layer="577" from-port="0" to-layer="578" to-port="4" />
		<edge from-layer="578" from-port="5" to-layer="579" to-port="1" />
		<edge from-layer="579" from-port="2" to-layer="580" to-port="0" />
		<edge from-layer="580" from-port="1" to-layer="1729" to-port="6" />
		<edge from-layer="581" from-port="0" to-layer="585" to-port="1" />
		<edge from-layer="582" from-port="0" to-layer="585" to-port="2" />
		<edge from-layer="583" from-port="0" to-layer="585" to-port="3" />
		<edge from-layer="584" from-port="0" to-layer="585" to-port="4" />
		<edge from-layer="585" from-port="5" to-layer="590" to-port="0" />
		<edge from-layer="586" from-port="0" to-layer="590" to-port="1" />
		<edge from-layer="587" from-port="0" to-layer="590" to-port="2" />
		<edge from-layer="588" from-port="0" to-layer="590" to-port="3" />
		<edge from-layer="589" from-port="0" to-layer="590" to-port="4" />
		<edge from-layer="590" from-port="5" to-layer="601" to-port="0" />
		<edge from-layer="591" from-port="0" to-layer="595" to-port="1" />
		<edge from-layer="592" from-port="0" to-layer="595" to-port="2" />
		<edge from-layer="593" from-port="0" to-layer="595" to-port="3" />
		<edge from-layer="594" from-port="0" to-layer="595" to-port="4" />
		<edge from-layer="595" from-port="5" to-layer="600" to-port="0" />
		<edge from-layer="596" from-port="0" to-layer="600" to-port="1" />
		<edge from-layer="597" from-port="0" to-layer="600" to-port="2" />
		<edge from-layer="598" from-port="0" to-layer="600" to-port="3" />
		<edge from-layer="599" from-port="0" to-layer="600" to-port="4" />
		<edge from-layer="600" from-port="5" to-layer="601" to-port="1" />
		<edge from-layer="601" from-port="2" to-layer="607" to-port="0" />
		<edge from-layer="602" from-port="0" to-layer="606" to-port="1" />
		<edge from-layer="603" from-port="0" to-layer="606" to-port="2" />
		<edge from-layer="604" from-port="0" to-layer="606" to-port="3" />
		<edge from-layer="605" from-port="0" to-layer="606" to-port="4" />
		<edge from-layer="606" from-port="5" to-layer="607" to-port="1" />
		<edge from-layer="607" from-port="2" to-layer="608" to-port="0" />
		<edge from-layer="608" from-port="1" to-layer="1729" to-port="7" />
		<edge from-layer="609" from-port="0" to-layer="613" to-port="1" />
		<edge from-layer="610" from-port="0" to-layer="613" to-port="2" />
		<edge from-layer="611" from-port="0" to-layer="613" to-port="3" />
		<edge from-layer="612" from-port="0" to-layer="613" to-port="4" />
		<edge from-layer="613" from-port="5" to-layer="618" to-port="0" />
		<edge from-layer="614" from-port="0" to-layer="618" to-port="1" />
		<edge from-layer="615" from-port="0" to-layer="618" to-port="2" />
		<edge from-layer="616" from-port="0" to-layer="618" to-port="3" />
		<edge from-layer="617" from-port="0" to-layer="618" to-port="4" />
		<edge from-layer="618" from-port="5" to-layer="629" to-port="0" />
		<edge from-layer="619" from-port="0" to-layer="623" to-port="1" />
		<edge from-layer="620" from-port="0" to-layer="623" to-port="2" />
		<edge from-layer="621" from-port="0" to-layer="623" to-port="3" />
		<edge from-layer="622" from-port="0" to-layer="623" to-port="4" />
		<edge from-layer="623" from-port="5" to-layer="628" to-port="0" />
		<edge from-layer="624" from-port="0" to-layer="628" to-port="1" />
		<edge from-layer="625" from-port="0" to-layer="628" to-port="2" />
		<edge from-layer="626" from-port="0" to-layer="628" to-port="3" />
		<edge from-layer="627" from-port="0" to-layer="628" to-port="4" />
		<edge from-layer="628" from-port="5" to-layer="629" to-port="1" />
		<edge from-layer="629" from-port="2" to-layer="635" to-port="0" />
		<edge from-layer="630" from-port="0" to-layer="634" to-port="1" />
		<edge from-layer="631" from-port="0" to-layer="634" to-port="2" />
		<edge from-layer="632" from-port="0" to-layer="634" to-port="3" />
		<edge from-layer="633" from-port="0" to-layer="634" to-port="4" />
		<edge from-layer="634" from-port="5" to-layer="635" to-port="1" />
		<edge from-layer="635" from-port="2" to-layer="636" to-port="0" />
		<edge from-layer="636" from-port="1" to-layer="1729" to-port="8" />
		<edge from-layer="637" from-port="0" to-layer="641" to-port="1" />
		<edge from-layer="638" from-port="0" to-layer="641" to-port="2" />
		<edge from-layer="639" from-port="0" to-layer="641" to-port="3" />
		<edge from-layer="640" from-port="0" to-layer="641" to-port="4" />
		<edge from-layer="641" from-port="5" to-layer="646" to-port="0" />
		<edge from-layer="642" from-port="0" to-layer="646" to-port="1" />
		<edge from-layer="643" from-port="0" to-layer="646" to-port="2" />
		<edge from-layer="644" from-port="0" to-layer="646" to-port="3" />
		<edge from-layer="645" from-port="0" to-layer="646" to-port="4" />
		<edge from-layer="646" from-port="5" to-layer="657" to-port="0" />
		<edge from-layer="647" from-port="0" to-layer="651" to-port="1" />
		<edge from-layer="648" from-port="0" to-layer="651" to-port="2" />
		<edge from-layer="649" from-port="0" to-layer="651" to-port="3" />
		<edge from-layer="650" from-port="0" to-layer="651" to-port="4" />
		<edge from-layer="651" from-port="5" to-layer="656" to-port="0" />
		<edge from-layer="652" from-port="0" to-layer="656" to-port="1" />
		<edge from-layer="653" from-port="0" to-layer="656" to-port="2" />
		<edge from-layer="654" from-port="0" to-layer="656" to-port="3" />
		<edge from-layer="655" from-port="0" to-layer="656" to-port="4" />
		<edge from-layer="656" from-port="5" to-layer="657" to-port="1" />
		<edge from-layer="657" from-port="2" to-layer="663" to-port="0" />
		<edge from-layer="658" from-port="0" to-layer="662" to-port="1" />
		<edge from-layer="659" from-port="0" to-layer="662" to-port="2" />
		<edge from-layer="660" from-port="0" to-layer="662" to-port="3" />
		<edge from-layer="661" from-port="0" to-layer="662" to-port="4" />
		<edge from-layer="662" from-port="5" to-layer="663" to-port="1" />
		<edge from-layer="663" from-port="2" to-layer="664" to-port="0" />
		<edge from-layer="664" from-port="1" to-layer="1729" to-port="9" />
		<edge from-layer="665" from-port="0" to-layer="669" to-port="1" />
		<edge from-layer="666" from-port="0" to-layer="669" to-port="2" />
		<edge from-layer="667" from-port="0" to-layer="669" to-port="3" />
		<edge from-layer="668" from-port="0" to-layer="669" to-port="4" />
		<edge from-layer="669" from-port="5" to-layer="674" to-port="0" />
		<edge from-layer="670" from-port="0" to-layer="674" to-port="1" />
		<edge from-layer="671" from-port="0" to-layer="674" to-port="2" />
		<edge from-layer="672" from-port="0" to-layer="674" to-port="3" />
		<edge from-layer="673" from-port="0" to-layer="674" to-port="4" />
		<edge from-layer="674" from-port="5" to-layer="685" to-port="0" />
		<edge from-layer="675" from-port="0" to-layer="679" to-port="1" />
		<edge from-layer="676" from-port="0" to-layer="679" to-port="2" />
		<edge from-layer="677" from-port="0" to-layer="679" to-port="3" />
		<edge from-layer="678" from-port="0" to-layer="679" to-port="4" />
		<edge from-layer="679" from-port="5" to-layer="684" to-port="0" />
		<edge from-layer="680" from-port="0" to-layer="684" to-port="1" />
		<edge from-layer="681" from-port="0" to-layer="684" to-port="2" />
		<edge from-layer="682" from-port="0" to-layer="684" to-port="3" />
		<edge from-layer="683" from-port="0" to-layer="684" to-port="4" />
		<edge from-layer="684" from-port="5" to-layer="685" to-port="1" />
		<edge from-layer="685" from-port="2" to-layer="691" to-port="0" />
		<edge from-layer="686" from-port="0" to-layer="690" to-port="1" />
		<edge from-layer="687" from-port="0" to-layer="690" to-port="2" />
		<edge from-layer="688" from-port="0" to-layer="690" to-port="3" />
		<edge from-layer="689" from-port="0" to-layer="690" to-port="4" />
		<edge from-layer="690" from-port="5" to-layer="691" to-port="1" />
		<edge from-layer="691" from-port="2" to-layer="692" to-port="0" />
		<edge from-layer="692" from-port="1" to-layer="1729" to-port="10" />
		<edge from-layer="693" from-port="0" to-layer="697" to-port="1" />
		<edge from-layer="694" from-port="0" to-layer="697" to-port="2" />
		<edge from-layer="695" from-port="0" to-layer="697" to-port="3" />
		<edge from-layer="696" from-port="0" to-layer="697" to-port="4" />
		<edge from-layer="697" from-port="5" to-layer="702" to-port="0" />
		<edge from-layer="698" from-port="0" to-layer="702" to-port="1" />
		<edge from-layer="699" from-port="0" to-layer="702" to-port="2" />
		<edge from-layer="700" from-port="0" to-layer="702" to-port="3" />
		<edge from-layer="701" from-port="0" to-layer="702" to-port="4" />
		<edge from-layer="702" from-port="5" to-layer="713" to-port="0" />
		<edge from-layer="703" from-port="0" to-layer="707" to-port="1" />
		<edge from-layer="704" from-port="0" to-layer="707" to-port="2" />
		<edge from-layer="705" from-port="0" to-layer="707" to-port="3" />
		<edge from-layer="706" from-port="0" to-layer="707" to-port="4" />
		<edge from-layer="707" from-port="5" to-layer="712" to-port="0" />
		<edge from-layer="708" from-port="0" to-layer="712" to-port="1" />
		<edge from-layer="709" from-port="0" to-layer="712" to-port="2" />
		<edge from-layer="710" from-port="0" to-layer="712" to-port="3" />
		<edge from-layer="711" from-port="0" to-layer="712" to-port="4" />
		<edge from-layer="712" from-port="5" to-layer="713" to-port="1" />
		<edge from-layer="713" from-port="2" to-layer="719" to-port="0" />
		<edge from-layer="714" from-port="0" to-layer="718" to-port="1" />
		<edge from-layer="715" from-port="0" to-layer="718" to-port="2" />
		<edge from-layer="716" from-port="0" to-layer="718" to-port="3" />
		<edge from-layer="717" from-port="0" to-layer="718" to-port="4" />
		<edge from-layer="718" from-port="5" to-layer="719" to-port="1" />
		<edge from-layer="719" from-port="2" to-layer="720" to-port="0" />
		<edge from-layer="720" from-port="1" to-layer="1729" to-port="11" />
		<edge from-layer="721" from-port="0" to-layer="725" to-port="1" />
		<edge from-layer="722" from-port="0" to-layer="725" to-port="2" />
		<edge from-layer="723" from-port="0" to-layer="725" to-port="3" />
		<edge from-layer="724" from-port="0" to-layer="725" to-port="4" />
		<edge from-layer="725" from-port="5" to-layer="730" to-port="0" />
		<edge from-layer="726" from-port="0" to-layer="730" to-port="1" />
		<edge from-layer="727" from-port="0" to-layer="730" to-port="2" />
		<edge from-layer="728" from-port="0" to-layer="730" to-port="3" />
		<edge from-layer="729" from-port="0" to-layer="730" to-port="4" />
		<edge from-layer="730" from-port="5" to-layer="741" to-port="0" />
		<edge from-layer="731" from-port="0" to-layer="735" to-port="1" />
		<edge from-layer="732" from-port="0" to-layer="735" to-port="2" />
		<edge from-layer="733" from-port="0" to-layer="735" to-port="3" />
		<edge from-layer="734" from-port="0" to-layer="735" to-port="4" />
		<edge from-layer="735" from-port="5" to-layer="740" to-port="0" />
		<edge from-layer="736" from-port="0" to-layer="740" to-port="1" />
		<edge from-layer="737" from-port="0" to-layer="740" to-port="2" />
		<edge from-layer="738" from-port="0" to-layer="740" to-port="3" />
		<edge from-layer="739" from-port="0" to-layer="740" to-port="4" />
		<edge from-layer="740" from-port="5" to-layer="741" to-port="1" />
		<edge from-layer="741" from-port="2" to-layer="747" to-port="0" />
		<edge from-layer="742" from-port="0" to-layer="746" to-port="1" />
		<edge from-layer="743" from-port="0" to-layer="746" to-port="2" />
		<edge from-layer="744" from-port="0" to-layer="746" to-port="3" />
		<edge from-layer="745" from-port="0" to-layer="746" to-port="4" />
		<edge from-layer="746" from-port="5" to-layer="747" to-port="1" />
		<edge from-layer="747" from-port="2" to-layer="748" to-port="0" />
		<edge from-layer="748" from-port="1" to-layer="1729" to-port="12" />
		<edge from-layer="749" from-port="0" to-layer="753" to-port="1" />
		<edge from-layer="750" from-port="0" to-layer="753" to-port="2" />
		<edge from-layer="751" from-port="0" to-layer="753" to-port="3" />
		<edge from-layer="752" from-port="0" to-layer="753" to-port="4" />
		<edge from-layer="753" from-port="5" to-layer="758" to-port="0" />
		<edge from-layer="754" from-port="0" to-layer="758" to-port="1" />
		<edge from-layer="755" from-port="0" to-layer="758" to-port="2" />
		<edge from-layer="756" from-port="0" to-layer="758" to-port="3" />
		<edge from-layer="757" from-port="0" to-layer="758" to-port="4" />
		<edge from-layer="758" from-port="5" to-layer="769" to-port="0" />
		<edge from-layer="759" from-port="0" to-layer="763" to-port="1" />
		<edge from-layer="760" from-port="0" to-layer="763" to-port="2" />
		<edge from-layer="761" from-port="0" to-layer="763" to-port="3" />
		<edge from-layer="762" from-port="0" to-layer="763" to-port="4" />
		<edge from-layer="763" from-port="5" to-layer="768" to-port="0" />
		<edge from-layer="764" from-port="0" to-layer="768" to-port="1" />
		<edge from-layer="765" from-port="0" to-layer="768" to-port="2" />
		<edge from-layer="766" from-port="0" to-layer="768" to-port="3" />
		<edge from-layer="767" from-port="0" to-layer="768" to-port="4" />
		<edge from-layer="768" from-port="5" to-layer="769" to-port="1" />
		<edge from-layer="769" from-port="2" to-layer="775" to-port="0" />
		<edge from-layer="770" from-port="0" to-layer="774" to-port="1" />
		<edge from-layer="771" from-port="0" to-layer="774" to-port="2" />
		<edge from-layer="772" from-port="0" to-layer="774" to-port="3" />
		<edge from-layer="773" from-port="0" to-layer="774" to-port="4" />
		<edge from-layer="774" from-port="5" to-layer="775" to-port="1" />
		<edge from-layer="775" from-port="2" to-layer="776" to-port="0" />
		<edge from-layer="776" from-port="1" to-layer="1729" to-port="13" />
		<edge from-layer="777" from-port="0" to-layer="781" to-port="1" />
		<edge from-layer="778" from-port="0" to-layer="781" to-port="2" />
		<edge from-layer="779" from-port="0" to-layer="781" to-port="3" />
		<edge from-layer="780" from-port="0" to-layer="781" to-port="4" />
		<edge from-layer="781" from-port="5" to-layer="786" to-port="0" />
		<edge from-layer="782" from-port="0" to-layer="786" to-port="1" />
		<edge from-layer="783" from-port="0" to-layer="786" to-port="2" />
		<edge from-layer="784" from-port="0" to-layer="786" to-port="3" />
		<edge from-layer="785" from-port="0" to-layer="786" to-port="4" />
		<edge from-layer="786" from-port="5" to-layer="797" to-port="0" />
		<edge from-layer="787" from-port="0" to-layer="791" to-port="1" />
		<edge from-layer="788" from-port="0" to-layer="791" to-port="2" />
		<edge from-layer="789" from-port="0" to-layer="791" to-port="3" />
		<edge from-layer="790" from-port="0" to-layer="791" to-port="4" />
		<edge from-layer="791" from-port="5" to-layer="796" to-port="0" />
		<edge from-layer="792" from-port="0" to-layer="796" to-port="1" />
		<edge from-layer="793" from-port="0" to-layer="796" to-port="2" />
		<edge from-layer="794" from-port="0" to-layer="796" to-port="3" />
		<edge from-layer="795" from-port="0" to-layer="796" to-port="4" />
		<edge from-layer="796" from-port="5" to-layer="797" to-port="1" />
		<edge from-layer="797" from-port="2" to-layer="803" to-port="0" />
		<edge from-layer="798" from-port="0" to-layer="802" to-port="1" />
		<edge from-layer="799" from-port="0" to-layer="802" to-port="2" />
		<edge from-layer="800" from-port="0" to-layer="802" to-port="3" />
		<edge from-layer="801" from-port="0" to-layer="802" to-port="4" />
		<edge from-layer="802" from-port="5" to-layer="803" to-port="1" />
		<edge from-layer="803" from-port="2" to-layer="804" to-port="0" />
		<edge from-layer="804" from-port="1" to-layer="1729" to-port="14" />
		<edge from-layer="805" from-port="0" to-layer="809" to-port="1" />
		<edge from-layer="806" from-port="0" to-layer="809" to-port="2" />
		<edge from-layer="807" from-port="0" to-layer="809" to-port="3" />
		<edge from-layer="808" from-port="0" to-layer="809" to-port="4" />
		<edge from-layer="809" from-port="5" to-layer="814" to-port="0" />
		<edge from-layer="810" from-port="0" to-layer="814" to-port="1" />
		<edge from-layer="811" from-port="0" to-layer="814" to-port="2" />
		<edge from-layer="812" from-port="0" to-layer="814" to-port="3" />
		<edge from-layer="813" from-port="0" to-layer="814" to-port="4" />
		<edge from-layer="814" from-port="5" to-layer="825" to-port="0" />
		<edge from-layer="815" from-port="0" to-layer="819" to-port="1" />
		<edge from-layer="816" from-port="0" to-layer="819" to-port="2" />
		<edge from-layer="817" from-port="0" to-layer="819" to-port="3" />
		<edge from-layer="818" from-port="0" to-layer="819" to-port="4" />
		<edge from-layer="819" from-port="5" to-layer="824" to-port="0" />
		<edge from-layer="820" from-port="0" to-layer="824" to-port="1" />
		<edge from-layer="821" from-port="0" to-layer="824" to-port="2" />
		<edge from-layer="822" from-port="0" to-layer="824" to-port="3" />
		<edge from-layer="823" from-port="0" to-layer="824" to-port="4" />
		<edge from-layer="824" from-port="5" to-layer="825" to-port="1" />
		<edge from-layer="825" from-port="2" to-layer="831" to-port="0" />
		<edge from-layer="826" from-port="0" to-layer="830" to-port="1" />
		<edge from-layer="827" from-port="0" to-layer="830" to-port="2" />
		<edge from-layer="828" from-port="0" to-layer="830" to-port="3" />
		<edge from-layer="829" from-port="0" to-layer="830" to-port="4" />
		<edge from-layer="830" from-port="5" to-layer="831" to-port="1" />
		<edge from-layer="831" from-port="2" to-layer="832" to-port="0" />
		<edge from-layer="832" from-port="1" to-layer="1729" to-port="15" />
		<edge from-layer="833" from-port="0" to-layer="837" to-port="1" />
		<edge from-layer="834" from-port="0" to-layer="837" to-port="2" />
		<edge from-layer="835" from-port="0" to-layer="837" to-port="3" />
		<edge from-layer="836" from-port="0" to-layer="837" to-port="4" />
		<edge from-layer="837" from-port="5" to-layer="842" to-port="0" />
		<edge from-layer="838" from-port="0" to-layer="842" to-port="1" />
		<edge from-layer="839" from-port="0" to-layer="842" to-port="2" />
		<edge from-layer="840" from-port="0" to-layer="842" to-port="3" />
		<edge from-layer="841" from-port="0" to-layer="842" to-port="4" />
		<edge from-layer="842" from-port="5" to-layer="853" to-port="0" />
		<edge from-layer="843" from-port="0" to-layer="847" to-port="1" />
		<edge from-layer="844" from-port="0" to-layer="847" to-port="2" />
		<edge from-layer="845" from-port="0" to-layer="847" to-port="3" />
		<edge from-layer="846" from-port="0" to-layer="847" to-port="4" />
		<edge from-layer="847" from-port="5" to-layer="852" to-port="0" />
		<edge from-layer="848" from-port="0" to-layer="852" to-port="1" />
		<edge from-layer="849" from-port="0" to-layer="852" to-port="2" />
		<edge from-layer="850" from-port="0" to-layer="852" to-port="3" />
		<edge from-layer="851" from-port="0" to-layer="852" to-port="4" />
		<edge from-layer="852" from-port="5" to-layer="853" to-port="1" />
		<edge from-layer="853" from-port="2" to-layer="859" to-port="0" />
		<edge from-layer="854" from-port="0" to-layer="858" to-port="1" />
		<edge from-layer="855" from-port="0" to-layer="858" to-port="2" />
		<edge from-layer="856" from-port="0" to-layer="858" to-port="3" />
		<edge from-layer="857" from-port="0" to-layer="858" to-port="4" />
		<edge from-layer="858" from-port="5" to-layer="859" to-port="1" />
		<edge from-layer="859" from-port="2" to-layer="860" to-port="0" />
		<edge from-layer="860" from-port="1" to-layer="1729" to-port="16" />
		<edge from-layer="861" from-port="0" to-layer="865" to-port="1" />
		<edge from-layer="862" from-port="0" to-layer="865" to-port="2" />
		<edge from-layer="863" from-port="0" to-layer="865" to-port="3" />
		<edge from-layer="864" from-port="0" to-layer="865" to-port="4" />
		<edge from-layer="865" from-port="5" to-layer="870" to-port="0" />
		<edge from-layer="866" from-port="0" to-layer="870" to-port="1" />
		<edge from-layer="867" from-port="0" to-layer="870" to-port="2" />
		<edge from-layer="868" from-port="0" to-layer="870" to-port="3" />
		<edge from-layer="869" from-port="0" to-layer="870" to-port="4" />
		<edge from-layer="870" from-port="5" to-layer="881" to-port="0" />
		<edge from-layer="871" from-port="0" to-layer="875" to-port="1" />
		<edge from-layer="872" from-port="0" to-layer="875" to-port="2" />
		<edge from-layer="873" from-port="0" to-layer="875" to-port="3" />
		<edge from-layer="874" from-port="0" to-layer="875" to-port="4" />
		<edge from-layer="875" from-port="5" to-layer="880" to-port="0" />
		<edge from-layer="876" from-port="0" to-layer="880" to-port="1" />
		<edge from-layer="877" from-port="0" to-layer="880" to-port="2" />
		<edge from-layer="878" from-port="0" to-layer="880" to-port="3" />
		<edge from-layer="879" from-port="0" to-layer="880" to-port="4" />
		<edge from-layer="880" from-port="5" to-layer="881" to-port="1" />
		<edge from-layer="881" from-port="2" to-layer="887" to-port="0" />
		<edge from-layer="882" from-port="0" to-layer="886" to-port="1" />
		<edge from-layer="883" from-port="0" to-layer="886" to-port="2" />
		<edge from-layer="884" from-port="0" to-layer="886" to-port="3" />
		<edge from-layer="885" from-port="0" to-layer="886" to-port="4" />
		<edge from-layer="886" from-port="5" to-layer="887" to-port="1" />
		<edge from-layer="887" from-port="2" to-layer="888" to-port="0" />
		<edge from-layer="888" from-port="1" to-layer="1729" to-port="17" />
		<edge from-layer="889" from-port="0" to-layer="893" to-port="1" />
		<edge from-layer="890" from-port="0" to-layer="893" to-port="2" />
		<edge from-layer="891" from-port="0" to-layer="893" to-port="3" />
		<edge from-layer="892" from-port="0" to-layer="893" to-port="4" />
		<edge from-layer="893" from-port="5" to-layer="898" to-port="0" />
		<edge from-layer="894" from-port="0" to-layer="898" to-port="1" />
		<edge from-layer="895" from-port="0" to-layer="898" to-port="2" />
		<edge from-layer="896" from-port="0" to-layer="898" to-port="3" />
		<edge from-layer="897" from-port="0" to-layer="898" to-port="4" />
		<edge from-layer="898" from-port="5" to-layer="909" to-port="0" />
		<edge from-layer="899" from-port="0" to-layer="903" to-port="1" />
		<edge from-layer="900" from-port="0" to-layer="903" to-port="2" />
		<edge from-layer="901" from-port="0" to-layer="903" to-port="3" />
		<edge from-layer="902" from-port="0" to-layer="903" to-port="4" />
		<edge from-layer="903" from-port="5" to-layer="908" to-port="0" />
		<edge from-layer="904" from-port="0" to-layer="908" to-port="1" />
		<edge from-layer="905" from-port="0" to-layer="908" to-port="2" />
		<edge from-layer="906" from-port="0" to-layer="908" to-port="3" />
		<edge from-layer="907" from-port="0" to-layer="908" to-port="4" />
		<edge from-layer="908" from-port="5" to-layer="909" to-port="1" />
		<edge from-layer="909" from-port="2" to-layer="915" to-port="0" />
		<edge from-layer="910" from-port="0" to-layer="914" to-port="1" />
		<edge from-layer="911" from-port="0" to-layer="914" to-port="2" />
		<edge from-layer="912" from-port="0" to-layer="914" to-port="3" />
		<edge from-layer="913" from-port="0" to-layer="914" to-port="4" />
		<edge from-layer="914" from-port="5" to-layer="915" to-port="1" />
		<edge from-layer="915" from-port="2" to-layer="916" to-port="0" />
		<edge from-layer="916" from-port="1" to-layer="1729" to-port="18" />
		<edge from-layer="917" from-port="0" to-layer="921" to-port="1" />
		<edge from-layer="918" from-port="0" to-layer="921" to-port="2" />
		<edge from-layer="919" from-port="0" to-layer="921" to-port="3" />
		<edge from-layer="920" from-port="0" to-layer="921" to-port="4" />
		<edge from-layer="921" from-port="5" to-layer="926" to-port="0" />
		<edge from-layer="922" from-port="0" to-layer="926" to-port="1" />
		<edge from-layer="923" from-port="0" to-layer="926" to-port="2" />
		<edge from-layer="924" from-port="0" to-layer="926" to-port="3" />
		<edge from-layer="925" from-port="0" to-layer="926" to-port="4" />
		<edge from-layer="926" from-port="5" to-layer="937" to-port="0" />
		<edge from-layer="927" from-port="0" to-layer="931" to-port="1" />
		<edge from-layer="928" from-port="0" to-layer="931" to-port="2" />
		<edge from-layer="929" from-port="0" to-layer="931" to-port="3" />
		<edge from-layer="930" from-port="0" to-layer="931" to-port="4" />
		<edge from-layer="931" from-port="5" to-layer="936" to-port="0" />
		<edge from-layer="932" from-port="0" to-layer="936" to-port="1" />
		<edge from-layer="933" from-port="0" to-layer="936" to-port="2" />
		<edge from-layer="934" from-port="0" to-layer="936" to-port="3" />
		<edge from-layer="935" from-port="0" to-layer="936" to-port="4" />
		<edge from-layer="936" from-port="5" to-layer="937" to-port="1" />
		<edge from-layer="937" from-port="2" to-layer="943" to-port="0" />
		<edge from-layer="938" from-port="0" to-layer="942" to-port="1" />
		<edge from-layer="939" from-port="0" to-layer="942" to-port="2" />
		<edge from-layer="940" from-port="0" to-layer="942" to-port="3" />
		<edge from-layer="941" from-port="0" to-layer="942" to-port="4" />
		<edge from-layer="942" from-port="5" to-layer="943" to-port="1" />
		<edge from-layer="943" from-port="2" to-layer="944" to-port="0" />
		<edge from-layer="944" from-port="1" to-layer="1729" to-port="19" />
		<edge from-layer="945" from-port="0" to-layer="949" to-port="1" />
		<edge from-layer="946" from-port="0" to-layer="949" to-port="2" />
		<edge from-layer="947" from-port="0" to-layer="949" to-port="3" />
		<edge from-layer="948" from-port="0" to-layer="949" to-port="4" />
		<edge from-layer="949" from-port="5" to-layer="954" to-port="0" />
		<edge from-layer="950" from-port="0" to-layer="954" to-port="1" />
		<edge from-layer="951" from-port="0" to-layer="954" to-port="2" />
		<edge from-layer="952" from-port="0" to-layer="954" to-port="3" />
		<edge from-layer="953" from-port="0" to-layer="954" to-port="4" />
		<edge from-layer="954" from-port="5" to-layer="965" to-port="0" />
		<edge from-layer="955" from-port="0" to-layer="959" to-port="1" />
		<edge from-layer="956" from-port="0" to-layer="959" to-port="2" />
		<edge from-layer="957" from-port="0" to-layer="959" to-port="3" />
		<edge from-layer="958" from-port="0" to-layer="959" to-port="4" />
		<edge from-layer="959" from-port="5" to-layer="964" to-port="0" />
		<edge from-layer="960" from-port="0" to-layer="964" to-port="1" />
		<edge from-layer="961" from-port="0" to-layer="964" to-port="2" />
		<edge from-layer="962" from-port="0" to-layer="964" to-port="3" />
		<edge from-layer="963" from-port="0" to-layer="964" to-port="4" />
		<edge from-layer="964" from-port="5" to-layer="965" to-port="1" />
		<edge from-layer="965" from-port="2" to-layer="971" to-port="0" />
		<edge from-layer="966" from-port="0" to-layer="970" to-port="1" />
		<edge from-layer="967" from-port="0" to-layer="970" to-port="2" />
		<edge from-layer="968" from-port="0" to-layer="970" to-port="3" />
		<edge from-layer="969" from-port="0" to-layer="970" to-port="4" />
		<edge from-layer="970" from-port="5" to-layer="971" to-port="1" />
		<edge from-layer="971" from-port="2" to-layer="972" to-port="0" />
		<edge from-layer="972" from-port="1" to-layer="1729" to-port="20" />
		<edge from-layer="973" from-port="0" to-layer="977" to-port="1" />
		<edge from-layer="974" from-port="0" to-layer="977" to-port="2" />
		<edge from-layer="975" from-port="0" to-layer="977" to-port="3" />
		<edge from-layer="976" from-port="0" to-layer="977" to-port="4" />
		<edge from-layer="977" from-port="5" to-layer="982" to-port="0" />
		<edge from-layer="978" from-port="0" to-layer="982" to-port="1" />
		<edge from-layer="979" from-port="0" to-layer="982" to-port="2" />
		<edge from-layer="980" from-port="0" to-layer="982" to-port="3" />
		<edge from-layer="981" from-port="0" to-layer="982" to-port="4" />
		<edge from-layer="982" from-port="5" to-layer="993" to-port="0" />
		<edge from-layer="983" from-port="0" to-layer="987" to-port="1" />
		<edge from-layer="984" from-port="0" to-layer="987" to-port="2" />
		<edge from-layer="985" from-port="0" to-layer="987" to-port="3" />
		<edge from-layer="986" from-port="0" to-layer="987" to-port="4" />
		<edge from-layer="987" from-port="5" to-layer="992" to-port="0" />
		<edge from-layer="988" from-port="0" to-layer="992" to-port="1" />
		<edge from-layer="989" from-port="0" to-layer="992" to-port="2" />
		<edge from-layer="990" from-port="0" to-layer="992" to-port="3" />
		<edge from-layer="991" from-port="0" to-layer="992" to-port="4" />
		<edge from-layer="992" from-port="5" to-layer="993" to-port="1" />
		<edge from-layer="993" from-port="2" to-layer="999" to-port="0" />
		<edge from-layer="994" from-port="0" to-layer="998" to-port="1" />
		<edge from-layer="995" from-port="0" to-layer="998" to-port="2" />
		<edge from-layer="996" from-port="0" to-layer="998" to-port="3" />
		<edge from-layer="997" from-port="0" to-layer="998" to-port="4" />
		<edge from-layer="998" from-port="5" to-layer="999" to-port="1" />
		<edge from-layer="999" from-port="2" to-layer="1000" to-port="0" />
		<edge from-layer="1000" from-port="1" to-layer="1729" to-port="21" />
		<edge from-layer="1001" from-port="0" to-layer="1005" to-port="1" />
		<edge from-layer="1002" from-port="0" to-layer="1005" to-port="2" />
		<edge from-layer="1003" from-port="0" to-layer="1005" to-port="3" />
		<edge from-layer="1004" from-port="0" to-layer="1005" to-port="4" />
		<edge from-layer="1005" from-port="5" to-layer="1010" to-port="0" />
		<edge from-layer="1006" from-port="0" to-layer="1010" to-port="1" />
		<edge from-layer="1007" from-port="0" to-layer="1010" to-port="2" />
		<edge from-layer="1008" from-port="0" to-layer="1010" to-port="3" />
		<edge from-layer="1009" from-port="0" to-layer="1010" to-port="4" />
		<edge from-layer="1010" from-port="5" to-layer="1021" to-port="0" />
		<edge from-layer="1011" from-port="0" to-layer="1015" to-port="1" />
		<edge from-layer="1012" from-port="0" to-layer="1015" to-port="2" />
		<edge from-layer="1013" from-port="0" to-layer="1015" to-port="3" />
		<edge from-layer="1014" from-port="0" to-layer="1015" to-port="4" />
		<edge from-layer="1015" from-port="5" to-layer="1020" to-port="0" />
		<edge from-layer="1016" from-port="0" to-layer="1020" to-port="1" />
		<edge from-layer="1017" from-port="0" to-layer="1020" to-port="2" />
		<edge from-layer="1018" from-port="0" to-layer="1020" to-port="3" />
		<edge from-layer="1019" from-port="0" to-layer="1020" to-port="4" />
		<edge from-layer="1020" from-port="5" to-layer="1021" to-port="1" />
		<edge from-layer="1021" from-port="2" to-layer="1027" to-port="0" />
		<edge from-layer="1022" from-port="0" to-layer="1026" to-port="1" />
		<edge from-layer="1023" from-port="0" to-layer="1026" to-port="2" />
		<edge from-layer="1024" from-port="0" to-layer="1026" to-port="3" />
		<edge from-layer="1025" from-port="0" to-layer="1026" to-port="4" />
		<edge from-layer="1026" from-port="5" to-layer="1027" to-port="1" />
		<edge from-layer="1027" from-port="2" to-layer="1028" to-port="0" />
		<edge from-layer="1028" from-port="1" to-layer="1729" to-port="22" />
		<edge from-layer="1029" from-port="0" to-layer="1033" to-port="1" />
		<edge from-layer="1030" from-port="0" to-layer="1033" to-port="2" />
		<edge from-layer="1031" from-port="0" to-layer="1033" to-port="3" />
		<edge from-layer="1032" from-port="0" to-layer="1033" to-port="4" />
		<edge from-layer="1033" from-port="5" to-layer="1038" to-port="0" />
		<edge from-layer="1034" from-port="0" to-layer="1038" to-port="1" />
		<edge from-layer="1035" from-port="0" to-layer="1038" to-port="2" />
		<edge from-layer="1036" from-port="0" to-layer="1038" to-port="3" />
		<edge from-layer="1037" from-port="0" to-layer="1038" to-port="4" />
		<edge from-layer="1038" from-port="5" to-layer="1049" to-port="0" />
		<edge from-layer="1039" from-port="0" to-layer="1043" to-port="1" />
		<edge from-layer="1040" from-port="0" to-layer="1043" to-port="2" />
		<edge from-layer="1041" from-port="0" to-layer="1043" to-port="3" />
		<edge from-layer="1042" from-port="0" to-layer="1043" to-port="4" />
		<edge from-layer="1043" from-port="5" to-layer="1048" to-port="0" />
		<edge from-layer="1044" from-port="0" to-layer="1048" to-port="1" />
		<edge from-layer="1045" from-port="0" to-layer="1048" to-port="2" />
		<edge from-layer="1046" from-port="0" to-layer="1048" to-port="3" />
		<edge from-layer="1047" from-port="0" to-layer="1048" to-port="4" />
		<edge from-layer="1048" from-port="5" to-layer="1049" to-port="1" />
		<edge from-layer="1049" from-port="2" to-layer="1055" to-port="0" />
		<edge from-layer="1050" from-port="0" to-layer="1054" to-port="1" />
		<edge from-layer="1051" from-port="0" to-layer="1054" to-port="2" />
		<edge from-layer="1052" from-port="0" to-layer="1054" to-port="3" />
		<edge from-layer="1053" from-port="0" to-layer="1054" to-port="4" />
		<edge from-layer="1054" from-port="5" to-layer="1055" to-port="1" />
		<edge from-layer="1055" from-port="2" to-layer="1056" to-port="0" />
		<edge from-layer="1056" from-port="1" to-layer="1729" to-port="23" />
		<edge from-layer="1057" from-port="0" to-layer="1061" to-port="1" />
		<edge from-layer="1058" from-port="0" to-layer="1061" to-port="2" />
		<edge from-layer="1059" from-port="0" to-layer="1061" to-port="3" />
		<edge from-layer="1060" from-port="0" to-layer="1061" to-port="4" />
		<edge from-layer="1061" from-port="5" to-layer="1066" to-port="0" />
		<edge from-layer="1062" from-port="0" to-layer="1066" to-port="1" />
		<edge from-layer="1063" from-port="0" to-layer="1066" to-port="2" />
		<edge from-layer="1064" from-port="0" to-layer="1066" to-port="3" />
		<edge from-layer="1065" from-port="0" to-layer="1066" to-port="4" />
		<edge from-layer="1066" from-port="5" to-layer="1077" to-port="0" />
		<edge from-layer="1067" from-port="0" to-layer="1071" to-port="1" />
		<edge from-layer="1068" from-port="0" to-layer="1071" to-port="2" />
		<edge from-layer="1069" from-port="0" to-layer="1071" to-port="3" />
		<edge from-layer="1070" from-port="0" to-layer="1071" to-port="4" />
		<edge from-layer="1071" from-port="5" to-layer="1076" to-port="0" />
		<edge from-layer="1072" from-port="0" to-layer="1076" to-port="1" />
		<edge from-layer="1073" from-port="0" to-layer="1076" to-port="2" />
		<edge from-layer="1074" from-port="0" to-layer="1076" to-port="3" />
		<edge from-layer="1075" from-port="0" to-layer="1076" to-port="4" />
		<edge from-layer="1076" from-port="5" to-layer="1077" to-port="1" />
		<edge from-layer="1077" from-port="2" to-layer="1083" to-port="0" />
		<edge from-layer="1078" from-port="0" to-layer="1082" to-port="1" />
		<edge from-layer="1079" from-port="0" to-layer="1082" to-port="2" />
		<edge from-layer="1080" from-port="0" to-layer="1082" to-port="3" />
		<edge from-layer="1081" from-port="0" to-layer="1082" to-port="4" />
		<edge from-layer="1082" from-port="5" to-layer="1083" to-port="1" />
		<edge from-layer="1083" from-port="2" to-layer="1084" to-port="0" />
		<edge from-layer="1084" from-port="1" to-layer="1729" to-port="24" />
		<edge from-layer="1085" from-port="0" to-layer="1089" to-port="1" />
		<edge from-layer="1086" from-port="0" to-layer="1089" to-port="2" />
		<edge from-layer="1087" from-port="0" to-layer="1089" to-port="3" />
		<edge from-layer="1088" from-port="0" to-layer="1089" to-port="4" />
		<edge from-layer="1089" from-port="5" to-layer="1094" to-port="0" />
		<edge from-layer="1090" from-port="0" to-layer="1094" to-port="1" />
		<edge from-layer="1091" from-port="0" to-layer="1094" to-port="2" />
		<edge from-layer="1092" from-port="0" to-layer="1094" to-port="3" />
		<edge from-layer="1093" from-port="0" to-layer="1094" to-port="4" />
		<edge from-layer="1094" from-port="5" to-layer="1105" to-port="0" />
		<edge from-layer="1095" from-port="0" to-layer="1099" to-port="1" />
		<edge from-layer="1096" from-port="0" to-layer="1099" to-port="2" />
		<edge from-layer="1097" from-port="0" to-layer="1099" to-port="3" />
		<edge from-layer="1098" from-port="0" to-layer="1099" to-port="4" />
		<edge from-layer="1099" from-port="5" to-layer="1104" to-port="0" />
		<edge from-layer="1100" from-port="0" to-layer="1104" to-port="1" />
		<edge from-layer="1101" from-port="0" to-layer="1104" to-port="2" />
		<edge from-layer="1102" from-port="0" to-layer="1104" to-port="3" />
		<edge from-layer="1103" from-port="0" to-layer="1104" to-port="4" />
		<edge from-layer="1104" from-port="5" to-layer="1105" to-port="1" />
		<edge from-layer="1105" from-port="2" to-layer="1111" to-port="0" />
		<edge from-layer="1106" from-port="0" to-layer="1110" to-port="1" />
		<edge from-layer="1107" from-port="0" to-layer="1110" to-port="2" />
		<edge from-layer="1108" from-port="0" to-layer="1110" to-port="3" />
		<edge from-layer="1109" from-port="0" to-layer="1110" to-port="4" />
		<edge from-layer="1110" from-port="5" to-layer="1111" to-port="1" />
		<edge from-layer="1111" from-port="2" to-layer="1112" to-port="0" />
		<edge from-layer="1112" from-port="1" to-layer="1729" to-port="25" />
		<edge from-layer="1113" from-port="0" to-layer="1117" to-port="1" />
		<edge from-layer="1114" from-port="0" to-layer="1117" to-port="2" />
		<edge from-layer="1115" from-port="0" to-layer="1117" to-port="3" />
		<edge from-layer="1116" from-port="0" to-layer="1117" to-port="4" />
		<edge from-layer="1117" from-port="5" to-layer="1122" to-port="0" />
		<edge from-layer="1118" from-port="0" to-layer="1122" to-port="1" />
		<edge from-layer="1119" from-port="0" to-layer="1122" to-port="2" />
		<edge from-layer="1120" from-port="0" to-layer="1122" to-port="3" />
		<edge from-layer="1121" from-port="0" to-layer="1122" to-port="4" />
		<edge from-layer="1122" from-port="5" to-layer="1133" to-port="0" />
		<edge from-layer="1123" from-port="0" to-layer="1127" to-port="1" />
		<edge from-layer="1124" from-port="0" to-layer="1127" to-port="2" />
		<edge from-layer="1125" from-port="0" to-layer="1127" to-port="3" />
		<edge from-layer="1126" from-port="0" to-layer="1127" to-port="4" />
		<edge from-layer="1127" from-port="5" to-layer="1132" to-port="0" />
		<edge from-layer="1128" from-port="0" to-layer="1132" to-port="1" />
		<edge from-layer="1129" from-port="0" to-layer="1132" to-port="2" />
		<edge from-layer="1130" from-port="0" to-layer="1132" to-port="3" />
		<edge from-layer="1131" from-port="0" to-layer="1132" to-port="4" />
		<edge from-layer="1132" from-port="5" to-layer="1133" to-port="1" />
		<edge from-layer="1133" from-port="2" to-layer="1139" to-port="0" />
		<edge from-layer="1134" from-port="0" to-layer="1138" to-port="1" />
		<edge from-layer="1135" from-port="0" to-layer="1138" to-port="2" />
		<edge from-layer="1136" from-port="0" to-layer="1138" to-port="3" />
		<edge from-layer="1137" from-port="0" to-layer="1138" to-port="4" />
		<edge from-layer="1138" from-port="5" to-layer="1139" to-port="1" />
		<edge from-layer="1139" from-port="2" to-layer="1140" to-port="0" />
		<edge from-layer="1140" from-port="1" to-layer="1729" to-port="26" />
		<edge from-layer="1141" from-port="0" to-layer="1145" to-port="1" />
		<edge from-layer="1142" from-port="0" to-layer="1145" to-port="2" />
		<edge from-layer="1143" from-port="0" to-layer="1145" to-port="3" />
		<edge from-layer="1144" from-port="0" to-layer="1145" to-port="4" />
		<edge from-layer="1145" from-port="5" to-layer="1150" to-port="0" />
		<edge from-layer="1146" from-port="0" to-layer="1150" to-port="1" />
		<edge from-layer="1147" from-port="0" to-layer="1150" to-port="2" />
		<edge from-layer="1148" from-port="0" to-layer="1150" to-port="3" />
		<edge from-layer="1149" from-port="0" to-layer="1150" to-port="4" />
		<edge from-layer="1150" from-port="5" to-layer="1161" to-port="0" />
		<edge from-layer="1151" from-port="0" to-layer="1155" to-port="1" />
		<edge from-layer="1152" from-port="0" to-layer="1155" to-port="2" />
		<edge from-layer="1153" from-port="0" to-layer="1155" to-port="3" />
		<edge from-layer="1154" from-port="0" to-layer="1155" to-port="4" />
		<edge from-layer="1155" from-port="5" to-layer="1160" to-port="0" />
		<edge from-layer="1156" from-port="0" to-layer="1160" to-port="1" />
		<edge from-layer="1157" from-port="0" to-layer="1160" to-port="2" />
		<edge from-layer="1158" from-port="0" to-layer="1160" to-port="3" />
		<edge from-layer="1159" from-port="0" to-layer="1160" to-port="4" />
		<edge from-layer="1160" from-port="5" to-layer="1161" to-port="1" />
		<edge from-layer="1161" from-port="2" to-layer="1167" to-port="0" />
		<edge from-layer="1162" from-port="0" to-layer="1166" to-port="1" />
		<edge from-layer="1163" from-port="0" to-layer="1166" to-port="2" />
		<edge from-layer="1164" from-port="0" to-layer="1166" to-port="3" />
		<edge from-layer="1165" from-port="0" to-layer="1166" to-port="4" />
		<edge from-layer="1166" from-port="5" to-layer="1167" to-port="1" />
		<edge from-layer="1167" from-port="2" to-layer="1168" to-port="0" />
		<edge from-layer="1168" from-port="1" to-layer="1729" to-port="27" />
		<edge from-layer="1169" from-port="0" to-layer="1173" to-port="1" />
		<edge from-layer="1170" from-port="0" to-layer="1173" to-port="2" />
		<edge from-layer="1171" from-port="0" to-layer="1173" to-port="3" />
		<edge from-layer="1172" from-port="0" to-layer="1173" to-port="4" />
		<edge from-layer="1173" from-port="5" to-layer="1178" to-port="0" />
		<edge from-layer="1174" from-port="0" to-layer="1178" to-port="1" />
		<edge from-layer="1175" from-port="0" to-layer="1178" to-port="2" />
		<edge from-layer="1176" from-port="0" to-layer="1178" to-port="3" />
		<edge from-layer="1177" from-port="0" to-layer="1178" to-port="4" />
		<edge from-layer="1178" from-port="5" to-layer="1189" to-port="0" />
		<edge from-layer="1179" from-port="0" to-layer="1183" to-port="1" />
		<edge from-layer="1180" from-port="0" to-layer="1183" to-port="2" />
		<edge from-layer="1181" from-port="0" to-layer="1183" to-port="3" />
		<edge from-layer="1182" from-port="0" to-layer="1183" to-port="4" />
		<edge from-layer="1183" from-port="5" to-layer="1188" to-port="0" />
		<edge from-layer="1184" from-port="0" to-layer="1188" to-port="1" />
		<edge from-layer="1185" from-port="0" to-layer="1188" to-port="2" />
		<edge from-layer="1186" from-port="0" to-layer="1188" to-port="3" />
		<edge from-layer="1187" from-port="0" to-layer="1188" to-port="4" />
		<edge from-layer="1188" from-port="5" to-layer="1189" to-port="1" />
		<edge from-layer="1189" from-port="2" to-layer="1195" to-port="0" />
		<edge from-layer="1190" from-port="0" to-layer="1194" to-port="1" />
		<edge from-layer="1191" from-port="0" to-layer="1194" to-port="2" />
		<edge from-layer="1192" from-port="0" to-layer="1194" to-port="3" />
		<edge from-layer="1193" from-port="0" to-layer="1194" to-port="4" />
		<edge from-layer="1194" from-port="5" to-layer="1195" to-port="1" />
		<edge from-layer="1195" from-port="2" to-layer="1196" to-port="0" />
		<edge from-layer="1196" from-port="1" to-layer="1729" to-port="28" />
		<edge from-layer="1197" from-port="0" to-layer="1201" to-port="1" />
		<edge from-layer="1198" from-port="0" to-layer="1201" to-port="2" />
		<edge from-layer="1199" from-port="0" to-layer="1201" to-port="3" />
		<edge from-layer="1200" from-port="0" to-layer="1201" to-port="4" />
		<edge from-layer="1201" from-port="5" to-layer="1206" to-port="0" />
		<edge from-layer="1202" from-port="0" to-layer="1206" to-port="1" />
		<edge from-layer="1203" from-port="0" to-layer="1206" to-port="2" />
		<edge from-layer="1204" from-port="0" to-layer="1206" to-port="3" />
		<edge from-layer="1205" from-port="0" to-layer="1206" to-port="4" />
		<edge from-layer="1206" from-port="5" to-layer="1217" to-port="0" />
		<edge from-layer="1207" from-port="0" to-layer="1211" to-port="1" />
		<edge from-layer="1208" from-port="0" to-layer="1211" to-port="2" />
		<edge from-layer="1209" from-port="0" to-layer="1211" to-port="3" />
		<edge from-layer="1210" from-port="0" to-layer="1211" to-port="4" />
		<edge from-layer="1211" from-port="5" to-layer="1216" to-port="0" />
		<edge from-layer="1212" from-port="0" to-layer="1216" to-port="1" />
		<edge from-layer="1213" from-port="0" to-layer="1216" to-port="2" />
		<edge from-layer="1214" from-port="0" to-layer="1216" to-port="3" />
		<edge from-layer="1215" from-port="0" to-layer="1216" to-port="4" />
		<edge from-layer="1216" from-port="5" to-layer="1217" to-port="1" />
		<edge from-layer="1217" from-port="2" to-layer="1223" to-port="0" />
		<edge from-layer="1218" from-port="0" to-layer="1222" to-port="1" />
		<edge from-layer="1219" from-port="0" to-layer="1222" to-port="2" />
		<edge from-layer="1220" from-port="0" to-layer="1222" to-port="3" />
		<edge from-layer="1221" from-port="0" to-layer="1222" to-port="4" />
		<edge from-layer="1222" from-port="5" to-layer="1223" to-port="1" />
		<edge from-layer="1223" from-port="2" to-layer="1224" to-port="0" />
		<edge from-layer="1224" from-port="1" to-layer="1729" to-port="29" />
		<edge from-layer="1225" from-port="0" to-layer="1229" to-port="1" />
		<edge from-layer="1226" from-port="0" to-layer="1229" to-port="2" />
		<edge from-layer="1227" from-port="0" to-layer="1229" to-port="3" />
		<edge from-layer="1228" from-port="0" to-layer="1229" to-port="4" />
		<edge from-layer="1229" from-port="5" to-layer="1234" to-port="0" />
		<edge from-layer="1230" from-port="0" to-layer="1234" to-port="1" />
		<edge from-layer="1231" from-port="0" to-layer="1234" to-port="2" />
		<edge from-layer="1232" from-port="0" to-layer="1234" to-port="3" />
		<edge from-layer="1233" from-port="0" to-layer="1234" to-port="4" />
		<edge from-layer="1234" from-port="5" to-layer="1245" to-port="0" />
		<edge from-layer="1235" from-port="0" to-layer="1239" to-port="1" />
		<edge from-layer="1236" from-port="0" to-layer="1239" to-port="2" />
		<edge from-layer="1237" from-port="0" to-layer="1239" to-port="3" />
		<edge from-layer="1238" from-port="0" to-layer="1239" to-port="4" />
		<edge from-layer="1239" from-port="5" to-layer="1244" to-port="0" />
		<edge from-layer="1240" from-port="0" to-layer="1244" to-port="1" />
		<edge from-layer="1241" from-port="0" to-layer="1244" to-port="2" />
		<edge from-layer="1242" from-port="0" to-layer="1244" to-port="3" />
		<edge from-layer="1243" from-port="0" to-layer="1244" to-port="4" />
		<edge from-layer="1244" from-port="5" to-layer="1245" to-port="1" />
		<edge from-layer="1245" from-port="2" to-layer="1251" to-port="0" />
		<edge from-layer="1246" from-port="0" to-layer="1250" to-port="1" />
		<edge from-layer="1247" from-port="0" to-layer="1250" to-port="2" />
		<edge from-layer="1248" from-port="0" to-layer="1250" to-port="3" />
		<edge from-layer="1249" from-port="0" to-layer="1250" to-port="4" />
		<edge from-layer="1250" from-port="5" to-layer="1251" to-port="1" />
		<edge from-layer="1251" from-port="2" to-layer="1252" to-port="0" />
		<edge from-layer="1252" from-port="1" to-layer="1729" to-port="30" />
		<edge from-layer="1253" from-port="0" to-layer="1257" to-port="1" />
		<edge from-layer="1254" from-port="0" to-layer="1257" to-port="2" />
		<edge from-layer="1255" from-port="0" to-layer="1257" to-port="3" />
		<edge from-layer="1256" from-port="0" to-layer="1257" to-port="4" />
		<edge from-layer="1257" from-port="5" to-layer="1262" to-port="0" />
		<edge from-layer="1258" from-port="0" to-layer="1262" to-port="1" />
		<edge from-layer="1259" from-port="0" to-layer="1262" to-port="2" />
		<edge from-layer="1260" from-port="0" to-layer="1262" to-port="3" />
		<edge from-layer="1261" from-port="0" to-layer="1262" to-port="4" />
		<edge from-layer="1262" from-port="5" to-layer="1273" to-port="0" />
		<edge from-layer="1263" from-port="0" to-layer="1267" to-port="1" />
		<edge from-layer="1264" from-port="0" to-layer="1267" to-port="2" />
		<edge from-layer="1265" from-port="0" to-layer="1267" to-port="3" />
		<edge from-layer="1266" from-port="0" to-layer="1267" to-port="4" />
		<edge from-layer="1267" from-port="5" to-layer="1272" to-port="0" />
		<edge from-layer="1268" from-port="0" to-layer="1272" to-port="1" />
		<edge from-layer="1269" from-port="0" to-layer="1272" to-port="2" />
		<edge from-layer="1270" from-port="0" to-layer="1272" to-port="3" />
		<edge from-layer="1271" from-port="0" to-layer="1272" to-port="4" />
		<edge from-layer="1272" from-port="5" to-layer="1273" to-port="1" />
		<edge from-layer="1273" from-port="2" to-layer="1279" to-port="0" />
		<edge from-layer="1274" from-port="0" to-layer="1278" to-port="1" />
		<edge from-layer="1275" from-port="0" to-layer="1278" to-port="2" />
		<edge from-layer="1276" from-port="0" to-layer="1278" to-port="3" />
		<edge from-layer="1277" from-port="0" to-layer="1278" to-port="4" />
		<edge from-layer="1278" from-port="5" to-layer="1279" to-port="1" />
		<edge from-layer="1279" from-port="2" to-layer="1280" to-port="0" />
		<edge from-layer="1280" from-port="1" to-layer="1729" to-port="31" />
		<edge from-layer="1281" from-port="0" to-layer="1285" to-port="1" />
		<edge from-layer="1282" from-port="0" to-layer="1285" to-port="2" />
		<edge from-layer="1283" from-port="0" to-layer="1285" to-port="3" />
		<edge from-layer="1284" from-port="0" to-layer="1285" to-port="4" />
		<edge from-layer="1285" from-port="5" to-layer="1290" to-port="0" />
		<edge from-layer="1286" from-port="0" to-layer="1290" to-port="1" />
		<edge from-layer="1287" from-port="0" to-layer="1290" to-port="2" />
		<edge from-layer="1288" from-port="0" to-layer="1290" to-port="3" />
		<edge from-layer="1289" from-port="0" to-layer="1290" to-port="4" />
		<edge from-layer="1290" from-port="5" to-layer="1301" to-port="0" />
		<edge from-layer="1291" from-port="0" to-layer="1295" to-port="1" />
		<edge from-layer="1292" from-port="0" to-layer="1295" to-port="2" />
		<edge from-layer="1293" from-port="0" to-layer="1295" to-port="3" />
		<edge from-layer="1294" from-port="0" to-layer="1295" to-port="4" />
		<edge from-layer="1295" from-port="5" to-layer="1300" to-port="0" />
		<edge from-layer="1296" from-port="0" to-layer="1300" to-port="1" />
		<edge from-layer="1297" from-port="0" to-layer="1300" to-port="2" />
		<edge from-layer="1298" from-port="0" to-layer="1300" to-port="3" />
		<edge from-layer="1299" from-port="0" to-layer="1300" to-port="4" />
		<edge from-layer="1300" from-port="5" to-layer="1301" to-port="1" />
		<edge from-layer="1301" from-port="2" to-layer="1307" to-port="0" />
		<edge from-layer="1302" from-port="0" to-layer="1306" to-port="1" />
		<edge from-layer="1303" from-port="0" to-layer="1306" to-port="2" />
		<edge from-layer="1304" from-port="0" to-layer="1306" to-port="3" />
		<edge from-layer="1305" from-port="0" to-layer="1306" to-port="4" />
		<edge from-layer="1306" from-port="5" to-layer="1307" to-port="1" />
		<edge from-layer="1307" from-port="2" to-layer="1308" to-port="0" />
		<edge from-layer="1308" from-port="1" to-layer="1729" to-port="32" />
		<edge from-layer="1309" from-port="0" to-layer="1313" to-port="1" />
		<edge from-layer="1310" from-port="0" to-layer="1313" to-port="2" />
		<edge from-layer="1311" from-port="0" to-layer="1313" to-port="3" />
		<edge from-layer="1312" from-port="0" to-layer="1313" to-port="4" />
		<edge from-layer="1313" from-port="5" to-layer="1318" to-port="0" />
		<edge from-layer="1314" from-port="0" to-layer="1318" to-port="1" />
		<edge from-layer="1315" from-port="0" to-layer="1318" to-port="2" />
		<edge from-layer="1316" from-port="0" to-layer="1318" to-port="3" />
		<edge from-layer="1317" from-port="0" to-layer="1318" to-port="4" />
		<edge from-layer="1318" from-port="5" to-layer="1329" to-port="0" />
		<edge from-layer="1319" from-port="0" to-layer="1323" to-port="1" />
		<edge from-layer="1320" from-port="0" to-layer="1323" to-port="2" />
		<edge from-layer="1321" from-port="0" to-layer="1323" to-port="3" />
		<edge from-layer="1322" from-port="0" to-layer="1323" to-port="4" />
		<edge from-layer="1323" from-port="5" to-layer="1328" to-port="0" />
		<edge from-layer="1324" from-port="0" to-layer="1328" to-port="1" />
		<edge from-layer="1325" from-port="0" to-layer="1328" to-port="2" />
		<edge from-layer="1326" from-port="0" to-layer="1328" to-port="3" />
		<edge from-layer="1327" from-port="0" to-layer="1328" to-port="4" />
		<edge from-layer="1328" from-port="5" to-layer="1329" to-port="1" />
		<edge from-layer="1329" from-port="2" to-layer="1335" to-port="0" />
		<edge from-layer="1330" from-port="0" to-layer="1334" to-port="1" />
		<edge from-layer="1331" from-port="0" to-layer="1334" to-port="2" />
		<edge from-layer="1332" from-port="0" to-layer="1334" to-port="3" />
		<edge from-layer="1333" from-port="0" to-layer="1334" to-port="4" />
		<edge from-layer="1334" from-port="5" to-layer="1335" to-port="1" />
		<edge from-layer="1335" from-port="2" to-layer="1336" to-port="0" />
		<edge from-layer="1336" from-port="1" to-layer="1729" to-port="33" />
		<edge from-layer="1337" from-port="0" to-layer="1341" to-port="1" />
		<edge from-layer="1338" from-port="0" to-layer="1341" to-port="2" />
		<edge from-layer="1339" from-port="0" to-layer="1341" to-port="3" />
		<edge from-layer="1340" from-port="0" to-layer="1341" to-port="4" />
		<edge from-layer="1341" from-port="5" to-layer="1346" to-port="0" />
		<edge from-layer="1342" from-port="0" to-layer="1346" to-port="1" />
		<edge from-layer="1343" from-port="0" to-layer="1346" to-port="2" />
		<edge from-layer="1344" from-port="0" to-layer="1346" to-port="3" />
		<edge from-layer="1345" from-port="0" to-layer="1346" to-port="4" />
		<edge from-layer="1346" from-port="5" to-layer="1357" to-port="0" />
		<edge from-layer="1347" from-port="0" to-layer="1351" to-port="1" />
		<edge from-layer="1348" from-port="0" to-layer="1351" to-port="2" />
		<edge from-layer="1349" from-port="0" to-layer="1351" to-port="3" />
		<edge from-layer="1350" from-port="0" to-layer="1351" to-port="4" />
		<edge from-layer="1351" from-port="5" to-layer="1356" to-port="0" />
		<edge from-layer="1352" from-port="0" to-layer="1356" to-port="1" />
		<edge from-layer="1353" from-port="0" to-layer="1356" to-port="2" />
		<edge from-layer="1354" from-port="0" to-layer="1356" to-port="3" />
		<edge from-layer="1355" from-port="0" to-layer="1356" to-port="4" />
		<edge from-layer="1356" from-port="5" to-layer="1357" to-port="1" />
		<edge from-layer="1357" from-port="2" to-layer="1363" to-port="0" />
		<edge from-layer="1358" from-port="0" to-layer="1362" to-port="1" />
		<edge from-layer="1359" from-port="0" to-layer="1362" to-port="2" />
		<edge from-layer="1360" from-port="0" to-layer="1362" to-port="3" />
		<edge from-layer="1361" from-port="0" to-layer="1362" to-port="4" />
		<edge from-layer="1362" from-port="5" to-layer="1363" to-port="1" />
		<edge from-layer="1363" from-port="2" to-layer="1364" to-port="0" />
		<edge from-layer="1364" from-port="1" to-layer="1729" to-port="34" />
		<edge from-layer="1365" from-port="0" to-layer="1369" to-port="1" />
		<edge from-layer="1366" from-port="0" to-layer="1369" to-port="2" />
		<edge from-layer="1367" from-port="0" to-layer="1369" to-port="3" />
		<edge from-layer="1368" from-port="0" to-layer="1369" to-port="4" />
		<edge from-layer="1369" from-port="5" to-layer="1374" to-port="0" />
		<edge from-layer="1370" from-port="0" to-layer="1374" to-port="1" />
		<edge from-layer="1371" from-port="0" to-layer="1374" to-port="2" />
		<edge from-layer="1372" from-port="0" to-layer="1374" to-port="3" />
		<edge from-layer="1373" from-port="0" to-layer="1374" to-port="4" />
		<edge from-layer="1374" from-port="5" to-layer="1385" to-port="0" />
		<edge from-layer="1375" from-port="0" to-layer="1379" to-port="1" />
		<edge from-layer="1376" from-port="0" to-layer="1379" to-port="2" />
		<edge from-layer="1377" from-port="0" to-layer="1379" to-port="3" />
		<edge from-layer="1378" from-port="0" to-layer="1379" to-port="4" />
		<edge from-layer="1379" from-port="5" to-layer="1384" to-port="0" />
		<edge from-layer="1380" from-port="0" to-layer="1384" to-port="1" />
		<edge from-layer="1381" from-port="0" to-layer="1384" to-port="2" />
		<edge from-layer="1382" from-port="0" to-layer="1384" to-port="3" />
		<edge from-layer="1383" from-port="0" to-layer="1384" to-port="4" />
		<edge from-layer="1384" from-port="5" to-layer="1385" to-port="1" />
		<edge from-layer="1385" from-port="2" to-layer="1391" to-port="0" />
		<edge from-layer="1386" from-port="0" to-layer="1390" to-port="1" />
		<edge from-layer="1387" from-port="0" to-layer="1390" to-port="2" />
		<edge from-layer="1388" from-port="0" to-layer="1390" to-port="3" />
		<edge from-layer="1389" from-port="0" to-layer="1390" to-port="4" />
		<edge from-layer="1390" from-port="5" to-layer="1391" to-port="1" />
		<edge from-layer="1391" from-port="2" to-layer="1392" to-port="0" />
		<edge from-layer="1392" from-port="1" to-layer="1729" to-port="35" />
		<edge from-layer="1393" from-port="0" to-layer="1397" to-port="1" />
		<edge from-layer="1394" from-port="0" to-layer="1397" to-port="2" />
		<edge from-layer="1395" from-port="0" to-layer="1397" to-port="3" />
		<edge from-layer="1396" from-port="0" to-layer="1397" to-port="4" />
		<edge from-layer="1397" from-port="5" to-layer="1402" to-port="0" />
		<edge from-layer="1398" from-port="0" to-layer="1402" to-port="1" />
		<edge from-layer="1399" from-port="0" to-layer="1402" to-port="2" />
		<edge from-layer="1400" from-port="0" to-layer="1402" to-port="3" />
		<edge from-layer="1401" from-port="0" to-layer="1402" to-port="4" />
		<edge from-layer="1402" from-port="5" to-layer="1413" to-port="0" />
		<edge from-layer="1403" from-port="0" to-layer="1407" to-port="1" />
		<edge from-layer="1404" from-port="0" to-layer="1407" to-port="2" />
		<edge from-layer="1405" from-port="0" to-layer="1407" to-port="3" />
		<edge from-layer="1406" from-port="0" to-layer="1407" to-port="4" />
		<edge from-layer="1407" from-port="5" to-layer="1412" to-port="0" />
		<edge from-layer="1408" from-port="0" to-layer="1412" to-port="1" />
		<edge from-layer="1409" from-port="0" to-layer="1412" to-port="2" />
		<edge from-layer="1410" from-port="0" to-layer="1412" to-port="3" />
		<edge from-layer="1411" from-port="0" to-layer="1412" to-port="4" />
		<edge from-layer="1412" from-port="5" to-layer="1413" to-port="1" />
		<edge from-layer="1413" from-port="2" to-layer="1419" to-port="0" />
		<edge from-layer="1414" from-port="0" to-layer="1418" to-port="1" />
		<edge from-layer="1415" from-port="0" to-layer="1418" to-port="2" />
		<edge from-layer="1416" from-port="0" to-layer="1418" to-port="3" />
		<edge from-layer="1417" from-port="0" to-layer="1418" to-port="4" />
		<edge from-layer="1418" from-port="5" to-layer="1419" to-port="1" />
		<edge from-layer="1419" from-port="2" to-layer="1420" to-port="0" />
		<edge from-layer="1420" from-port="1" to-layer="1729" to-port="36" />
		<edge from-layer="1421" from-port="0" to-layer="1425" to-port="1" />
		<edge from-layer="1422" from-port="0" to-layer="1425" to-port="2" />
		<edge from-layer="1423" from-port="0" to-layer="1425" to-port="3" />
		<edge from-layer="1424" from-port="0" to-layer="1425" to-port="4" />
		<edge from-layer="1425" from-port="5" to-layer="1430" to-port="0" />
		<edge from-layer="1426" from-port="0" to-layer="1430" to-port="1" />
		<edge from-layer="1427" from-port="0" to-layer="1430" to-port="2" />
		<edge from-layer="1428" from-port="0" to-layer="1430" to-port="3" />
		<edge from-layer="1429" from-port="0" to-layer="1430" to-port="4" />
		<edge from-layer="1430" from-port="5" to-layer="1441" to-port="0" />
		<edge from-layer="1431" from-port="0" to-layer="1435" to-port="1" />
		<edge from-layer="1432" from-port="0" to-layer="1435" to-port="2" />
		<edge from-layer="1433" from-port="0" to-layer="1435" to-port="3" />
		<edge from-layer="1434" from-port="0" to-layer="1435" to-port="4" />
		<edge from-layer="1435" from-port="5" to-layer="1440" to-port="0" />
		<edge from-layer="1436" from-port="0" to-layer="1440" to-port="1" />
		<edge from-layer="1437" from-port="0" to-layer="1440" to-port="2" />
		<edge from-layer="1438" from-port="0" to-layer="1440" to-port="3" />
		<edge from-layer="1439" from-port="0" to-layer="1440" to-port="4" />
		<edge from-layer="1440" from-port="5" to-layer="1441" to-port="1" />
		<edge from-layer="1441" from-port="2" to-layer="1447" to-port="0" />
		<edge from-layer="1442" from-port="0" to-layer="1446" to-port="1" />
		<edge from-layer="1443" from-port="0" to-layer="1446" to-port="2" />
		<edge from-layer="1444" from-port="0" to-layer="1446" to-port="3" />
		<edge from-layer="1445" from-port="0" to-layer="1446" to-port="4" />
		<edge from-layer="1446" from-port="5" to-layer="1447" to-port="1" />
		<edge from-layer="1447" from-port="2" to-layer="1448" to-port="0" />
		<edge from-layer="1448" from-port="1" to-layer="1729" to-port="37" />
		<edge from-layer="1449" from-port="0" to-layer="1453" to-port="1" />
		<edge from-layer="1450" from-port="0" to-layer="1453" to-port="2" />
		<edge from-layer="1451" from-port="0" to-layer="1453" to-port="3" />
		<edge from-layer="1452" from-port="0" to-layer="1453" to-port="4" />
		<edge from-layer="1453" from-port="5" to-layer="1458" to-port="0" />
		<edge from-layer="1454" from-port="0" to-layer="1458" to-port="1" />
		<edge from-layer="1455" from-port="0" to-layer="1458" to-port="2" />
		<edge from-layer="1456" from-port="0" to-layer="1458" to-port="3" />
		<edge from-layer="1457" from-port="0" to-layer="1458" to-port="4" />
		<edge from-layer="1458" from-port="5" to-layer="1469" to-port="0" />
		<edge from-layer="1459" from-port="0" to-layer="1463" to-port="1" />
		<edge from-layer="1460" from-port="0" to-layer="1463" to-port="2" />
		<edge from-layer="1461" from-port="0" to-layer="1463" to-port="3" />
		<edge from-layer="1462" from-port="0" to-layer="1463" to-port="4" />
		<edge from-layer="1463" from-port="5" to-layer="1468" to-port="0" />
		<edge from-layer="1464" from-port="0" to-layer="1468" to-port="1" />
		<edge from-layer="1465" from-port="0" to-layer="1468" to-port="2" />
		<edge from-layer="1466" from-port="0" to-layer="1468" to-port="3" />
		<edge from-layer="1467" from-port="0" to-layer="1468" to-port="4" />
		<edge from-layer="1468" from-port="5" to-layer="1469" to-port="1" />
		<edge from-layer="1469" from-port="2" to-layer="1475" to-port="0" />
		<edge from-layer="1470" from-port="0" to-layer="1474" to-port="1" />
		<edge from-layer="1471" from-port="0" to-layer="1474" to-port="2" />
		<edge from-layer="1472" from-port="0" to-layer="1474" to-port="3" />
		<edge from-layer="1473" from-port="0" to-layer="1474" to-port="4" />
		<edge from-layer="1474" from-port="5" to-layer="1475" to-port="1" />
		<edge from-layer="1475" from-port="2" to-layer="1476" to-port="0" />
		<edge from-layer="1476" from-port="1" to-layer="1729" to-port="38" />
		<edge from-layer="1477" from-port="0" to-layer="1481" to-port="1" />
		<edge from-layer="1478" from-port="0" to-layer="1481" to-port="2" />
		<edge from-layer="1479" from-port="0" to-layer="1481" to-port="3" />
		<edge from-layer="1480" from-port="0" to-layer="1481" to-port="4" />
		<edge from-layer="1481" from-port="5" to-layer="1486" to-port="0" />
		<edge from-layer="1482" from-port="0" to-layer="1486" to-port="1" />
		<edge from-layer="1483" from-port="0" to-layer="1486" to-port="2" />
		<edge from-layer="1484" from-port="0" to-layer="1486" to-port="3" />
		<edge from-layer="1485" from-port="0" to-layer="1486" to-port="4" />
		<edge from-layer="1486" from-port="5" to-layer="1497" to-port="0" />
		<edge from-layer="1487" from-port="0" to-layer="1491" to-port="1" />
		<edge from-layer="1488" from-port="0" to-layer="1491" to-port="2" />
		<edge from-layer="1489" from-port="0" to-layer="1491" to-port="3" />
		<edge from-layer="1490" from-port="0" to-layer="1491" to-port="4" />
		<edge from-layer="1491" from-port="5" to-layer="1496" to-port="0" />
		<edge from-layer="1492" from-port="0" to-layer="1496" to-port="1" />
		<edge from-layer="1493" from-port="0" to-layer="1496" to-port="2" />
		<edge from-layer="1494" from-port="0" to-layer="1496" to-port="3" />
		<edge from-layer="1495" from-port="0" to-layer="1496" to-port="4" />
		<edge from-layer="1496" from-port="5" to-layer="1497" to-port="1" />
		<edge from-layer="1497" from-port="2" to-layer="1503" to-port="0" />
		<edge from-layer="1498" from-port="0" to-layer="1502" to-port="1" />
		<edge from-layer="1499" from-port="0" to-layer="1502" to-port="2" />
		<edge from-layer="1500" from-port="0" to-layer="1502" to-port="3" />
		<edge from-layer="1501" from-port="0" to-layer="1502" to-port="4" />
		<edge from-layer="1502" from-port="5" to-layer="1503" to-port="1" />
		<edge from-layer="1503" from-port="2" to-layer="1504" to-port="0" />
		<edge from-layer="1504" from-port="1" to-layer="1729" to-port="39" />
		<edge from-layer="1505" from-port="0" to-layer="1509" to-port="1" />
		<edge from-layer="1506" from-port="0" to-layer="1509" to-port="2" />
		<edge from-layer="1507" from-port="0" to-layer="1509" to-port="3" />
		<edge from-layer="1508" from-port="0" to-layer="1509" to-port="4" />
		<edge from-layer="1509" from-port="5" to-layer="1514" to-port="0" />
		<edge from-layer="1510" from-port="0" to-layer="1514" to-port="1" />
		<edge from-layer="1511" from-port="0" to-layer="1514" to-port="2" />
		<edge from-layer="1512" from-port="0" to-layer="1514" to-port="3" />
		<edge from-layer="1513" from-port="0" to-layer="1514" to-port="4" />
		<edge from-layer="1514" from-port="5" to-layer="1525" to-port="0" />
		<edge from-layer="1515" from-port="0" to-layer="1519" to-port="1" />
		<edge from-layer="1516" from-port="0" to-layer="1519" to-port="2" />
		<edge from-layer="1517" from-port="0" to-layer="1519" to-port="3" />
		<edge from-layer="1518" from-port="0" to-layer="1519" to-port="4" />
		<edge from-layer="1519" from-port="5" to-layer="1524" to-port="0" />
		<edge from-layer="1520" from-port="0" to-layer="1524" to-port="1" />
		<edge from-layer="1521" from-port="0" to-layer="1524" to-port="2" />
		<edge from-layer="1522" from-port="0" to-layer="1524" to-port="3" />
		<edge from-layer="1523" from-port="0" to-layer="1524" to-port="4" />
		<edge from-layer="1524" from-port="5" to-layer="1525" to-port="1" />
		<edge from-layer="1525" from-port="2" to-layer="1531" to-port="0" />
		<edge from-layer="1526" from-port="0" to-layer="1530" to-port="1" />
		<edge from-layer="1527" from-port="0" to-layer="1530" to-port="2" />
		<edge from-layer="1528" from-port="0" to-layer="1530" to-port="3" />
		<edge from-layer="1529" from-port="0" to-layer="1530" to-port="4" />
		<edge from-layer="1530" from-port="5" to-layer="1531" to-port="1" />
		<edge from-layer="1531" from-port="2" to-layer="1532" to-port="0" />
		<edge from-layer="1532" from-port="1" to-layer="1729" to-port="40" />
		<edge from-layer="1533" from-port="0" to-layer="1537" to-port="1" />
		<edge from-layer="1534" from-port="0" to-layer="1537" to-port="2" />
		<edge from-layer="1535" from-port="0" to-layer="1537" to-port="3" />
		<edge from-layer="1536" from-port="0" to-layer="1537" to-port="4" />
		<edge from-layer="1537" from-port="5" to-layer="1542" to-port="0" />
		<edge from-layer="1538" from-port="0" to-layer="1542" to-port="1" />
		<edge from-layer="1539" from-port="0" to-layer="1542" to-port="2" />
		<edge from-layer="1540" from-port="0" to-layer="1542" to-port="3" />
		<edge from-layer="1541" from-port="0" to-layer="1542" to-port="4" />
		<edge from-layer="1542" from-port="5" to-layer="1553" to-port="0" />
		<edge from-layer="1543" from-port="0" to-layer="1547" to-port="1" />
		<edge from-layer="1544" from-port="0" to-layer="1547" to-port="2" />
		<edge from-layer="1545" from-port="0" to-layer="1547" to-port="3" />
		<edge from-layer="1546" from-port="0" to-layer="1547" to-port="4" />
		<edge from-layer="1547" from-port="5" to-layer="1552" to-port="0" />
		<edge from-layer="1548" from-port="0" to-layer="1552" to-port="1" />
		<edge from-layer="1549" from-port="0" to-layer="1552" to-port="2" />
		<edge from-layer="1550" from-port="0" to-layer="1552" to-port="3" />
		<edge from-layer="1551" from-port="0" to-layer="1552" to-port="4" />
		<edge from-layer="1552" from-port="5" to-layer="1553" to-port="1" />
		<edge from-layer="1553" from-port="2" to-layer="1559" to-port="0" />
		<edge from-layer="1554" from-port="0" to-layer="1558" to-port="1" />
		<edge from-layer="1555" from-port="0" to-layer="1558" to-port="2" />
		<edge from-layer="1556" from-port="0" to-layer="1558" to-port="3" />
		<edge from-layer="1557" from-port="0" to-layer="1558" to-port="4" />
		<edge from-layer="1558" from-port="5" to-layer="1559" to-port="1" />
		<edge from-layer="1559" from-port="2" to-layer="1560" to-port="0" />
		<edge from-layer="1560" from-port="1" to-layer="1729" to-port="41" />
		<edge from-layer="1561" from-port="0" to-layer="1565" to-port="1" />
		<edge from-layer="1562" from-port="0" to-layer="1565" to-port="2" />
		<edge from-layer="1563" from-port="0" to-layer="1565" to-port="3" />
		<edge from-layer="1564" from-port="0" to-layer="1565" to-port="4" />
		<edge from-layer="1565" from-port="5" to-layer="1570" to-port="0" />
		<edge from-layer="1566" from-port="0" to-layer="1570" to-port="1" />
		<edge from-layer="1567" from-port="0" to-layer="1570" to-port="2" />
		<edge from-layer="1568" from-port="0" to-layer="1570" to-port="3" />
		<edge from-layer="1569" from-port="0" to-layer="1570" to-port="4" />
		<edge from-layer="1570" from-port="5" to-layer="1581" to-port="0" />
		<edge from-layer="1571" from-port="0" to-layer="1575" to-port="1" />
		<edge from-layer="1572" from-port="0" to-layer="1575" to-port="2" />
		<edge from-layer="1573" from-port="0" to-layer="1575" to-port="3" />
		<edge from-layer="1574" from-port="0" to-layer="1575" to-port="4" />
		<edge from-layer="1575" from-port="5" to-layer="1580" to-port="0" />
		<edge from-layer="1576" from-port="0" to-layer="1580" to-port="1" />
		<edge from-layer="1577" from-port="0" to-layer="1580" to-port="2" />
		<edge from-layer="1578" from-port="0" to-layer="1580" to-port="3" />
		<edge from-layer="1579" from-port="0" to-layer="1580" to-port="4" />
		<edge from-layer="1580" from-port="5" to-layer="1581" to-port="1" />
		<edge from-layer="1581" from-port="2" to-layer="1587" to-port="0" />
		<edge from-layer="1582" from-port="0" to-layer="1586" to-port="1" />
		<edge from-layer="1583" from-port="0" to-layer="1586" to-port="2" />
		<edge from-layer="1584" from-port="0" to-layer="1586" to-port="3" />
		<edge from-layer="1585" from-port="0" to-layer="1586" to-port="4" />
		<edge from-layer="1586" from-port="5" to-layer="1587" to-port="1" />
		<edge from-layer="1587" from-port="2" to-layer="1588" to-port="0" />
		<edge from-layer="1588" from-port="1" to-layer="1729" to-port="42" />
		<edge from-layer="1589" from-port="0" to-layer="1593" to-port="1" />
		<edge from-layer="1590" from-port="0" to-layer="1593" to-port="2" />
		<edge from-layer="1591" from-port="0" to-layer="1593" to-port="3" />
		<edge from-layer="1592" from-port="0" to-layer="1593" to-port="4" />
		<edge from-layer="1593" from-port="5" to-layer="1598" to-port="0" />
		<edge from-layer="1594" from-port="0" to-layer="1598" to-port="1" />
		<edge from-layer="1595" from-port="0" to-layer="1598" to-port="2" />
		<edge from-layer="1596" from-port="0" to-layer="1598" to-port="3" />
		<edge from-layer="1597" from-port="0" to-layer="1598" to-port="4" />
		<edge from-layer="1598" from-port="5" to-layer="1609" to-port="0" />
		<edge from-layer="1599" from-port="0" to-layer="1603" to-port="1" />
		<edge from-layer="1600" from-port="0" to-layer="1603" to-port="2" />
		<edge from-layer="1601" from-port="0" to-layer="1603" to-port="3" />
		<edge from-layer="1602" from-port="0" to-layer="1603" to-port="4" />
		<edge from-layer="1603" from-port="5" to-layer="1608" to-port="0" />
		<edge from-layer="1604" from-port="0" to-layer="1608" to-port="1" />
		<edge from-layer="1605" from-port="0" to-layer="1608" to-port="2" />
		<edge from-layer="1606" from-port="0" to-layer="1608" to-port="3" />
		<edge from-layer="1607" from-port="0" to-layer="1608" to-port="4" />
		<edge from-layer="1608" from-port="5" to-layer="1609" to-port="1" />
		<edge from-layer="1609" from-port="2" to-layer="1615" to-port="0" />
		<edge from-layer="1610" from-port="0" to-layer="1614" to-port="1" />
		<edge from-layer="1611" from-port="0" to-layer="1614" to-port="2" />
		<edge from-layer="1612" from-port="0" to-layer="1614" to-port="3" />
		<edge from-layer="1613" from-port="0" to-layer="1614" to-port="4" />
		<edge from-layer="1614" from-port="5" to-layer="1615" to-port="1" />
		<edge from-layer="1615" from-port="2" to-layer="1616" to-port="0" />
		<edge from-layer="1616" from-port="1" to-layer="1729" to-port="43" />
		<edge from-layer="1617" from-port="0" to-layer="1621" to-port="1" />
		<edge from-layer="1618" from-port="0" to-layer="1621" to-port="2" />
		<edge from-layer="1619" from-port="0" to-layer="1621" to-port="3" />
		<edge from-layer="1620" from-port="0" to-layer="1621" to-port="4" />
		<edge from-layer="1621" from-port="5" to-layer="1626" to-port="0" />
		<edge from-layer="1622" from-port="0" to-layer="1626" to-port="1" />
		<edge from-layer="1623" from-port="0" to-layer="1626" to-port="2" />
		<edge from-layer="1624" from-port="0" to-layer="1626" to-port="3" />
		<edge from-layer="1625" from-port="0" to-layer="1626" to-port="4" />
		<edge from-layer="1626" from-port="5" to-layer="1637" to-port="0" />
		<edge from-layer="1627" from-port="0" to-layer="1631" to-port="1" />
		<edge from-layer="1628" from-port="0" to-layer="1631" to-port="2" />
		<edge from-layer="1629" from-port="0" to-layer="1631" to-port="3" />
		<edge from-layer="1630" from-port="0" to-layer="1631" to-port="4" />
		<edge from-layer="1631" from-port="5" to-layer="1636" to-port="0" />
		<edge from-layer="1632" from-port="0" to-layer="1636" to-port="1" />
		<edge from-layer="1633" from-port="0" to-layer="1636" to-port="2" />
		<edge from-layer="1634" from-port="0" to-layer="1636" to-port="3" />
		<edge from-layer="1635" from-port="0" to-layer="1636" to-port="4" />
		<edge from-layer="1636" from-port="5" to-layer="1637" to-port="1" />
		<edge from-layer="1637" from-port="2" to-layer="1643" to-port="0" />
		<edge from-layer="1638" from-port="0" to-layer="1642" to-port="1" />
		<edge from-layer="1639" from-port="0" to-layer="1642" to-port="2" />
		<edge from-layer="1640" from-port="0" to-layer="1642" to-port="3" />
		<edge from-layer="1641" from-port="0" to-layer="1642" to-port="4" />
		<edge from-layer="1642" from-port="5" to-layer="1643" to-port="1" />
		<edge from-layer="1643" from-port="2" to-layer="1644" to-port="0" />
		<edge from-layer="1644" from-port="1" to-layer="1729" to-port="44" />
		<edge from-layer="1645" from-port="0" to-layer="1649" to-port="1" />
		<edge from-layer="1646" from-port="0" to-layer="1649" to-port="2" />
		<edge from-layer="1647" from-port="0" to-layer="1649" to-port="3" />
		<edge from-layer="1648" from-port="0" to-layer="1649" to-port="4" />
		<edge from-layer="1649" from-port="5" to-layer="1654" to-port="0" />
		<edge from-layer="1650" from-port="0" to-layer="1654" to-port="1" />
		<edge from-layer="1651" from-port="0" to-layer="1654" to-port="2" />
		<edge from-layer="1652" from-port="0" to-layer="1654" to-port="3" />
		<edge from-layer="1653" from-port="0" to-layer="1654" to-port="4" />
		<edge from-layer="1654" from-port="5" to-layer="1665" to-port="0" />
		<edge from-layer="1655" from-port="0" to-layer="1659" to-port="1" />
		<edge from-layer="1656" from-port="0" to-layer="1659" to-port="2" />
		<edge from-layer="1657" from-port="0" to-layer="1659" to-port="3" />
		<edge from-layer="1658" from-port="0" to-layer="1659" to-port="4" />
		<edge from-layer="1659" from-port="5" to-layer="1664" to-port="0" />
		<edge from-layer="1660" from-port="0" to-layer="1664" to-port="1" />
		<edge from-layer="1661" from-port="0" to-layer="1664" to-port="2" />
		<edge from-layer="1662" from-port="0" to-layer="1664" to-port="3" />
		<edge from-layer="1663" from-port="0" to-layer="1664" to-port="4" />
		<edge from-layer="1664" from-port="5" to-layer="1665" to-port="1" />
		<edge from-layer="1665" from-port="2" to-layer="1671" to-port="0" />
		<edge from-layer="1666" from-port="0" to-layer="1670" to-port="1" />
		<edge from-layer="1667" from-port="0" to-layer="1670" to-port="2" />
		<edge from-layer="1668" from-port="0" to-layer="1670" to-port="3" />
		<edge from-layer="1669" from-port="0" to-layer="1670" to-port="4" />
		<edge from-layer="1670" from-port="5" to-layer="1671" to-port="1" />
		<edge from-layer="1671" from-port="2" to-layer="1672" to-port="0" />
		<edge from-layer="1672" from-port="1" to-layer="1729" to-port="45" />
		<edge from-layer="1673" from-port="0" to-layer="1677" to-port="1" />
		<edge from-layer="1674" from-port="0" to-layer="1677" to-port="2" />
		<edge from-layer="1675" from-port="0" to-layer="1677" to-port="3" />
		<edge from-layer="1676" from-port="0" to-layer="1677" to-port="4" />
		<edge from-layer="1677" from-port="5" to-layer="1682" to-port="0" />
		<edge from-layer="1678" from-port="0" to-layer="1682" to-port="1" />
		<edge from-layer="1679" from-port="0" to-layer="1682" to-port="2" />
		<edge from-layer="1680" from-port="0" to-layer="1682" to-port="3" />
		<edge from-layer="1681" from-port="0" to-layer="1682" to-port="4" />
		<edge from-layer="1682" from-port="5" to-layer="1693" to-port="0" />
		<edge from-layer="1683" from-port="0" to-layer="1687" to-port="1" />
		<edge from-layer="1684" from-port="0" to-layer="1687" to-port="2" />
		<edge from-layer="1685" from-port="0" to-layer="1687" to-port="3" />
		<edge from-layer="1686" from-port="0" to-layer="1687" to-port="4" />
		<edge from-layer="1687" from-port="5" to-layer="1692" to-port="0" />
		<edge from-layer="1688" from-port="0" to-layer="1692" to-port="1" />
		<edge from-layer="1689" from-port="0" to-layer="1692" to-port="2" />
		<edge from-layer="1690" from-port="0" to-layer="1692" to-port="3" />
		<edge from-layer="1691" from-port="0" to-layer="1692" to-port="4" />
		<edge from-layer="1692" from-port="5" to-layer="1693" to-port="1" />
		<edge from-layer="1693" from-port="2" to-layer="1699" to-port="0" />
		<edge from-layer="1694" from-port="0" to-layer="1698" to-port="1" />
		<edge from-layer="1695" from-port="0" to-layer="1698" to-port="2" />
		<edge from-layer="1696" from-port="0" to-layer="1698" to-port="3" />
		<edge from-layer="1697" from-port="0" to-layer="1698" to-port="4" />
		<edge from-layer="1698" from-port="5" to-layer="1699" to-port="1" />
		<edge from-layer="1699" from-port="2" to-layer="1700" to-port="0" />
		<edge from-layer="1700" from-port="1" to-layer="1729" to-port="46" />
		<edge from-layer="1701" from-port="0" to-layer="1705" to-port="1" />
		<edge from-layer="1702" from-port="0" to-layer="1705" to-port="2" />
		<edge from-layer="1703" from-port="0" to-layer="1705" to-port="3" />
		<edge from-layer="1704" from-port="0" to-layer="1705" to-port="4" />
		<edge from-layer="1705" from-port="5" to-layer="1710" to-port="0" />
		<edge from-layer="1706" from-port="0" to-layer="1710" to-port="1" />
		<edge from-layer="1707" from-port="0" to-layer="1710" to-port="2" />
		<edge from-layer="1708" from-port="0" to-layer="1710" to-port="3" />
		<edge from-layer="1709" from-port="0" to-layer="1710" to-port="4" />
		<edge from-layer="1710" from-port="5" to-layer="1721" to-port="0" />
		<edge from-layer="1711" from-port="0" to-layer="1715" to-port="1" />
		<edge from-layer="1712" from-port="0" to-layer="1715" to-port="2" />
		<edge from-layer="1713" from-port="0" to-layer="1715" to-port="3" />
		<edge from-layer="1714" from-port="0" to-layer="1715" to-port="4" />
		<edge from-layer="1715" from-port="5" to-layer="1720" to-port="0" />
		<edge from-layer="1716" from-port="0" to-layer="1720" to-port="1" />
		<edge from-layer="1717" from-port="0" to-layer="1720" to-port="2" />
		<edge from-layer="1718" from-port="0" to-layer="1720" to-port="3" />
		<edge from-layer="1719" from-port="0" to-layer="1720" to-port="4" />
		<edge from-layer="1720" from-port="5" to-layer="1721" to-port="1" />
		<edge from-layer="1721" from-port="2" to-layer="1727" to-port="0" />
		<edge from-layer="1722" from-port="0" to-layer="1726" to-port="1" />
		<edge from-layer="1723" from-port="0" to-layer="1726" to-port="2" />
		<edge from-layer="1724" from-port="0" to-layer="1726" to-port="3" />
		<edge from-layer="1725" from-port="0" to-layer="1726" to-port="4" />
		<edge from-layer="1726" from-port="5" to-layer="1727" to-port="1" />
		<edge from-layer="1727" from-port="2" to-layer="1728" to-port="0" />
		<edge from-layer="1728" from-port="1" to-layer="1729" to-port="47" />
		<edge from-layer="1729" from-port="48" to-layer="1731" to-port="0" />
		<edge from-layer="1730" from-port="0" to-layer="1731" to-port="1" />
		<edge from-layer="1731" from-port="2" to-layer="1736" to-port="0" />
		<edge from-layer="1731" from-port="2" to-layer="2170" to-port="0" />
		<edge from-layer="1732" from-port="0" to-layer="1736" to-port="1" />
		<edge from-layer="1733" from-port="0" to-layer="1736" to-port="2" />
		<edge from-layer="1734" from-port="0" to-layer="1736" to-port="3" />
		<edge from-layer="1735" from-port="0" to-layer="1736" to-port="4" />
		<edge from-layer="1736" from-port="5" to-layer="1741" to-port="0" />
		<edge from-layer="1737" from-port="0" to-layer="1738" to-port="0" />
		<edge from-layer="1738" from-port="1" to-layer="1740" to-port="0" />
		<edge from-layer="1739" from-port="0" to-layer="1740" to-port="1" />
		<edge from-layer="1740" from-port="2" to-layer="1741" to-port="1" />
		<edge from-layer="1741" from-port="2" to-layer="1745" to-port="0" />
		<edge from-layer="1741" from-port="2" to-layer="1752" to-port="0" />
		<edge from-layer="1742" from-port="0" to-layer="1751" to-port="0" />
		<edge from-layer="1742" from-port="0" to-layer="1744" to-port="0" />
		<edge from-layer="1743" from-port="0" to-layer="1749" to-port="0" />
		<edge from-layer="1743" from-port="0" to-layer="1750" to-port="0" />
		<edge from-layer="1744" from-port="1" to-layer="1750" to-port="1" />
		<edge from-layer="1745" from-port="1" to-layer="1746" to-port="0" />
		<edge from-layer="1746" from-port="1" to-layer="1748" to-port="0" />
		<edge from-layer="1747" from-port="0" to-layer="1748" to-port="1" />
		<edge from-layer="1748" from-port="2" to-layer="1749" to-port="1" />
		<edge from-layer="1749" from-port="2" to-layer="1750" to-port="2" />
		<edge from-layer="1750" from-port="3" to-layer="1751" to-port="1" />
		<edge from-layer="1751" from-port="2" to-layer="1752" to-port="1" />
		<edge from-layer="1752" from-port="2" to-layer="1753" to-port="0" />
		<edge from-layer="1753" from-port="1" to-layer="1758" to-port="0" />
		<edge from-layer="1754" from-port="0" to-layer="1758" to-port="1" />
		<edge from-layer="1755" from-port="0" to-layer="1758" to-port="2" />
		<edge from-layer="1756" from-port="0" to-layer="1758" to-port="3" />
		<edge from-layer="1757" from-port="0" to-layer="1758" to-port="4" />
		<edge from-layer="1758" from-port="5" to-layer="1802" to-port="1" />
		<edge from-layer="1758" from-port="5" to-layer="1763" to-port="0" />
		<edge from-layer="1759" from-port="0" to-layer="1760" to-port="0" />
		<edge from-layer="1760" from-port="1" to-layer="1762" to-port="0" />
		<edge from-layer="1761" from-port="0" to-layer="1762" to-port="1" />
		<edge from-layer="1762" from-port="2" to-layer="1763" to-port="1" />
		<edge from-layer="1763" from-port="2" to-layer="1774" to-port="0" />
		<edge from-layer="1763" from-port="2" to-layer="1767" to-port="0" />
		<edge from-layer="1764" from-port="0" to-layer="1773" to-port="0" />
		<edge from-layer="1764" from-port="0" to-layer="1766" to-port="0" />
		<edge from-layer="1765" from-port="0" to-layer="1771" to-port="0" />
		<edge from-layer="1765" from-port="0" to-layer="1772" to-port="0" />
		<edge from-layer="1766" from-port="1" to-layer="1772" to-port="1" />
		<edge from-layer="1767" from-port="1" to-layer="1768" to-port="0" />
		<edge from-layer="1768" from-port="1" to-layer="1770" to-port="0" />
		<edge from-layer="1769" from-port="0" to-layer="1770" to-port="1" />
		<edge from-layer="1770" from-port="2" to-layer="1771" to-port="1" />
		<edge from-layer="1771" from-port="2" to-layer="1772" to-port="2" />
		<edge from-layer="1772" from-port="3" to-layer="1773" to-port="1" />
		<edge from-layer="1773" from-port="2" to-layer="1774" to-port="1" />
		<edge from-layer="1774" from-port="2" to-layer="1775" to-port="0" />
		<edge from-layer="1775" from-port="1" to-layer="1780" to-port="0" />
		<edge from-layer="1776" from-port="0" to-layer="1780" to-port="1" />
		<edge from-layer="1777" from-port="0" to-layer="1780" to-port="2" />
		<edge from-layer="1778" from-port="0" to-layer="1780" to-port="3" />
		<edge from-layer="1779" from-port="0" to-layer="1780" to-port="4" />
		<edge from-layer="1780" from-port="5" to-layer="1785" to-port="0" />
		<edge from-layer="1781" from-port="0" to-layer="1782" to-port="0" />
		<edge from-layer="1782" from-port="1" to-layer="1784" to-port="0" />
		<edge from-layer="1783" from-port="0" to-layer="1784" to-port="1" />
		<edge from-layer="1784" from-port="2" to-layer="1785" to-port="1" />
		<edge from-layer="1785" from-port="2" to-layer="1789" to-port="0" />
		<edge from-layer="1785" from-port="2" to-layer="1796" to-port="0" />
		<edge from-layer="1786" from-port="0" to-layer="1788" to-port="0" />
		<edge from-layer="1786" from-port="0" to-layer="1795" to-port="0" />
		<edge from-layer="1787" from-port="0" to-layer="1793" to-port="0" />
		<edge from-layer="1787" from-port="0" to-layer="1794" to-port="0" />
		<edge from-layer="1788" from-port="1" to-layer="1794" to-port="1" />
		<edge from-layer="1789" from-port="1" to-layer="1790" to-port="0" />
		<edge from-layer="1790" from-port="1" to-layer="1792" to-port="0" />
		<edge from-layer="1791" from-port="0" to-layer="1792" to-port="1" />
		<edge from-layer="1792" from-port="2" to-layer="1793" to-port="1" />
		<edge from-layer="1793" from-port="2" to-layer="1794" to-port="2" />
		<edge from-layer="1794" from-port="3" to-layer="1795" to-port="1" />
		<edge from-layer="1795" from-port="2" to-layer="1796" to-port="1" />
		<edge from-layer="1796" from-port="2" to-layer="1801" to-port="0" />
		<edge from-layer="1797" from-port="0" to-layer="1801" to-port="1" />
		<edge from-layer="1798" from-port="0" to-layer="1801" to-port="2" />
		<edge from-layer="1799" from-port="0" to-layer="1801" to-port="3" />
		<edge from-layer="1800" from-port="0" to-layer="1801" to-port="4" />
		<edge from-layer="1801" from-port="5" to-layer="1802" to-port="0" />
		<edge from-layer="1802" from-port="2" to-layer="1803" to-port="0" />
		<edge from-layer="1803" from-port="1" to-layer="1808" to-port="0" />
		<edge from-layer="1804" from-port="0" to-layer="1808" to-port="1" />
		<edge from-layer="1805" from-port="0" to-layer="1808" to-port="2" />
		<edge from-layer="1806" from-port="0" to-layer="1808" to-port="3" />
		<edge from-layer="1807" from-port="0" to-layer="1808" to-port="4" />
		<edge from-layer="1808" from-port="5" to-layer="1856" to-port="0" />
		<edge from-layer="1808" from-port="5" to-layer="2032" to-port="1" />
		<edge from-layer="1808" from-port="5" to-layer="1813" to-port="0" />
		<edge from-layer="1809" from-port="0" to-layer="1810" to-port="0" />
		<edge from-layer="1810" from-port="1" to-layer="1812" to-port="0" />
		<edge from-layer="1811" from-port="0" to-layer="1812" to-port="1" />
		<edge from-layer="1812" from-port="2" to-layer="1813" to-port="1" />
		<edge from-layer="1813" from-port="2" to-layer="1817" to-port="0" />
		<edge from-layer="1813" from-port="2" to-layer="1824" to-port="0" />
		<edge from-layer="1814" from-port="0" to-layer="1816" to-port="0" />
		<edge from-layer="1814" from-port="0" to-layer="1823" to-port="0" />
		<edge from-layer="1815" from-port="0" to-layer="1821" to-port="0" />
		<edge from-layer="1815" from-port="0" to-layer="1822" to-port="0" />
		<edge from-layer="1816" from-port="1" to-layer="1822" to-port="1" />
		<edge from-layer="1817" from-port="1" to-layer="1818" to-port="0" />
		<edge from-layer="1818" from-port="1" to-layer="1820" to-port="0" />
		<edge from-layer="1819" from-port="0" to-layer="1820" to-port="1" />
		<edge from-layer="1820" from-port="2" to-layer="1821" to-port="1" />
		<edge from-layer="1821" from-port="2" to-layer="1822" to-port="2" />
		<edge from-layer="1822" from-port="3" to-layer="1823" to-port="1" />
		<edge from-layer="1823" from-port="2" to-layer="1824" to-port="1" />
		<edge from-layer="1824" from-port="2" to-layer="1825" to-port="0" />
		<edge from-layer="1825" from-port="1" to-layer="1830" to-port="0" />
		<edge from-layer="1826" from-port="0" to-layer="1830" to-port="1" />
		<edge from-layer="1827" from-port="0" to-layer="1830" to-port="2" />
		<edge from-layer="1828" from-port="0" to-layer="1830" to-port="3" />
		<edge from-layer="1829" from-port="0" to-layer="1830" to-port="4" />
		<edge from-layer="1830" from-port="5" to-layer="1835" to-port="0" />
		<edge from-layer="1831" from-port="0" to-layer="1832" to-port="0" />
		<edge from-layer="1832" from-port="1" to-layer="1834" to-port="0" />
		<edge from-layer="1833" from-port="0" to-layer="1834" to-port="1" />
		<edge from-layer="1834" from-port="2" to-layer="1835" to-port="1" />
		<edge from-layer="1835" from-port="2" to-layer="1839" to-port="0" />
		<edge from-layer="1835" from-port="2" to-layer="1846" to-port="0" />
		<edge from-layer="1836" from-port="0" to-layer="1838" to-port="0" />
		<edge from-layer="1836" from-port="0" to-layer="1845" to-port="0" />
		<edge from-layer="1837" from-port="0" to-layer="1843" to-port="0" />
		<edge from-layer="1837" from-port="0" to-layer="1844" to-port="0" />
		<edge from-layer="1838" from-port="1" to-layer="1844" to-port="1" />
		<edge from-layer="1839" from-port="1" to-layer="1840" to-port="0" />
		<edge from-layer="1840" from-port="1" to-layer="1842" to-port="0" />
		<edge from-layer="1841" from-port="0" to-layer="1842" to-port="1" />
		<edge from-layer="1842" from-port="2" to-layer="1843" to-port="1" />
		<edge from-layer="1843" from-port="2" to-layer="1844" to-port="2" />
		<edge from-layer="1844" from-port="3" to-layer="1845" to-port="1" />
		<edge from-layer="1845" from-port="2" to-layer="1846" to-port="1" />
		<edge from-layer="1846" from-port="2" to-layer="1851" to-port="0" />
		<edge from-layer="1847" from-port="0" to-layer="1851" to-port="1" />
		<edge from-layer="1848" from-port="0" to-layer="1851" to-port="2" />
		<edge from-layer="1849" from-port="0" to-layer="1851" to-port="3" />
		<edge from-layer="1850" from-port="0" to-layer="1851" to-port="4" />
		<edge from-layer="1851" from-port="5" to-layer="1873" to-port="0" />
		<edge from-layer="1852" from-port="0" to-layer="1853" to-port="0" />
		<edge from-layer="1853" from-port="1" to-layer="1855" to-port="0" />
		<edge from-layer="1854" from-port="0" to-layer="1855" to-port="1" />
		<edge from-layer="1855" from-port="2" to-layer="1856" to-port="1" />
		<edge from-layer="1856" from-port="2" to-layer="1860" to-port="0" />
		<edge from-layer="1856" from-port="2" to-layer="1867" to-port="0" />
		<edge from-layer="1857" from-port="0" to-layer="1866" to-port="0" />
		<edge from-layer="1857" from-port="0" to-layer="1859" to-port="0" />
		<edge from-layer="1858" from-port="0" to-layer="1865" to-port="0" />
		<edge from-layer="1858" from-port="0" to-layer="1864" to-port="0" />
		<edge from-layer="1859" from-port="1" to-layer="1865" to-port="1" />
		<edge from-layer="1860" from-port="1" to-layer="1861" to-port="0" />
		<edge from-layer="1861" from-port="1" to-layer="1863" to-port="0" />
		<edge from-layer="1862" from-port="0" to-layer="1863" to-port="1" />
		<edge from-layer="1863" from-port="2" to-layer="1864" to-port="1" />
		<edge from-layer="1864" from-port="2" to-layer="1865" to-port="2" />
		<edge from-layer="1865" from-port="3" to-layer="1866" to-port="1" />
		<edge from-layer="1866" from-port="2" to-layer="1867" to-port="1" />
		<edge from-layer="1867" from-port="2" to-layer="1872" to-port="0" />
		<edge from-layer="1868" from-port="0" to-layer="1872" to-port="1" />
		<edge from-layer="1869" from-port="0" to-layer="1872" to-port="2" />
		<edge from-layer="1870" from-port="0" to-layer="1872" to-port="3" />
		<edge from-layer="1871" from-port="0" to-layer="1872" to-port="4" />
		<edge from-layer="1872" from-port="5" to-layer="1873" to-port="1" />
		<edge from-layer="1873" from-port="2" to-layer="1874" to-port="0" />
		<edge from-layer="1874" from-port="1" to-layer="1879" to-port="0" />
		<edge from-layer="1875" from-port="0" to-layer="1879" to-port="1" />
		<edge from-layer="1876" from-port="0" to-layer="1879" to-port="2" />
		<edge from-layer="1877" from-port="0" to-layer="1879" to-port="3" />
		<edge from-layer="1878" from-port="0" to-layer="1879" to-port="4" />
		<edge from-layer="1879" from-port="5" to-layer="1961" to-port="1" />
		<edge from-layer="1879" from-port="5" to-layer="1927" to-port="0" />
		<edge from-layer="1879" from-port="5" to-layer="1884" to-port="0" />
		<edge from-layer="1880" from-port="0" to-layer="1881" to-port="0" />
		<edge from-layer="1881" from-port="1" to-layer="1883" to-port="0" />
		<edge from-layer="1882" from-port="0" to-layer="1883" to-port="1" />
		<edge from-layer="1883" from-port="2" to-layer="1884" to-port="1" />
		<edge from-layer="1884" from-port="2" to-layer="1888" to-port="0" />
		<edge from-layer="1884" from-port="2" to-layer="1895" to-port="0" />
		<edge from-layer="1885" from-port="0" to-layer="1887" to-port="0" />
		<edge from-layer="1885" from-port="0" to-layer="1894" to-port="0" />
		<edge from-layer="1886" from-port="0" to-layer="1893" to-port="0" />
		<edge from-layer="1886" from-port="0" to-layer="1892" to-port="0" />
		<edge from-layer="1887" from-port="1" to-layer="1893" to-port="1" />
		<edge from-layer="1888" from-port="1" to-layer="1889" to-port="0" />
		<edge from-layer="1889" from-port="1" to-layer="1891" to-port="0" />
		<edge from-layer="1890" from-port="0" to-layer="1891" to-port="1" />
		<edge from-layer="1891" from-port="2" to-layer="1892" to-port="1" />
		<edge from-layer="1892" from-port="2" to-layer="1893" to-port="2" />
		<edge from-layer="1893" from-port="3" to-layer="1894" to-port="1" />
		<edge from-layer="1894" from-port="2" to-layer="1895" to-port="1" />
		<edge from-layer="1895" from-port="2" to-layer="1896" to-port="0" />
		<edge from-layer="1896" from-port="1" to-layer="1901" to-port="0" />
		<edge from-layer="1897" from-port="0" to-layer="1901" to-port="1" />
		<edge from-layer="1898" from-port="0" to-layer="1901" to-port="2" />
		<edge from-layer="1899" from-port="0" to-layer="1901" to-port="3" />
		<edge from-layer="1900" from-port="0" to-layer="1901" to-port="4" />
		<edge from-layer="1901" from-port="5" to-layer="1906" to-port="0" />
		<edge from-layer="1902" from-port="0" to-layer="1903" to-port="0" />
		<edge from-layer="1903" from-port="1" to-layer="1905" to-port="0" />
		<edge from-layer="1904" from-port="0" to-layer="1905" to-port="1" />
		<edge from-layer="1905" from-port="2" to-layer="1906" to-port="1" />
		<edge from-layer="1906" from-port="2" to-layer="1917" to-port="0" />
		<edge from-layer="1906" from-port="2" to-layer="1910" to-port="0" />
		<edge from-layer="1907" from-port="0" to-layer="1916" to-port="0" />
		<edge from-layer="1907" from-port="0" to-layer="1909" to-port="0" />
		<edge from-layer="1908" from-port="0" to-layer="1915" to-port="0" />
		<edge from-layer="1908" from-port="0" to-layer="1914" to-port="0" />
		<edge from-layer="1909" from-port="1" to-layer="1915" to-port="1" />
		<edge from-layer="1910" from-port="1" to-layer="1911" to-port="0" />
		<edge from-layer="1911" from-port="1" to-layer="1913" to-port="0" />
		<edge from-layer="1912" from-port="0" to-layer="1913" to-port="1" />
		<edge from-layer="1913" from-port="2" to-layer="1914" to-port="1" />
		<edge from-layer="1914" from-port="2" to-layer="1915" to-port="2" />
		<edge from-layer="1915" from-port="3" to-layer="1916" to-port="1" />
		<edge from-layer="1916" from-port="2" to-layer="1917" to-port="1" />
		<edge from-layer="1917" from-port="2" to-layer="1922" to-port="0" />
		<edge from-layer="1918" from-port="0" to-layer="1922" to-port="1" />
		<edge from-layer="1919" from-port="0" to-layer="1922" to-port="2" />
		<edge from-layer="1920" from-port="0" to-layer="1922" to-port="3" />
		<edge from-layer="1921" from-port="0" to-layer="1922" to-port="4" />
		<edge from-layer="1922" from-port="5" to-layer="1944" to-port="0" />
		<edge from-layer="1923" from-port="0" to-layer="1924" to-port="0" />
		<edge from-layer="1924" from-port="1" to-layer="1926" to-port="0" />
		<edge from-layer="1925" from-port="0" to-layer="1926" to-port="1" />
		<edge from-layer="1926" from-port="2" to-layer="1927" to-port="1" />
		<edge from-layer="1927" from-port="2" to-layer="1931" to-port="0" />
		<edge from-layer="1927" from-port="2" to-layer="1938" to-port="0" />
		<edge from-layer="1928" from-port="0" to-layer="1930" to-port="0" />
		<edge from-layer="1928" from-port="0" to-layer="1937" to-port="0" />
		<edge from-layer="1929" from-port="0" to-layer="1936" to-port="0" />
		<edge from-layer="1929" from-port="0" to-layer="1935" to-port="0" />
		<edge from-layer="1930" from-port="1" to-layer="1936" to-port="1" />
		<edge from-layer="1931" from-port="1" to-layer="1932" to-port="0" />
		<edge from-layer="1932" from-port="1" to-layer="1934" to-port="0" />
		<edge from-layer="1933" from-port="0" to-layer="1934" to-port="1" />
		<edge from-layer="1934" from-port="2" to-layer="1935" to-port="1" />
		<edge from-layer="1935" from-port="2" to-layer="1936" to-port="2" />
		<edge from-layer="1936" from-port="3" to-layer="1937" to-port="1" />
		<edge from-layer="1937" from-port="2" to-layer="1938" to-port="1" />
		<edge from-layer="1938" from-port="2" to-layer="1943" to-port="0" />
		<edge from-layer="1939" from-port="0" to-layer="1943" to-port="1" />
		<edge from-layer="1940" from-port="0" to-layer="1943" to-port="2" />
		<edge from-layer="1941" from-port="0" to-layer="1943" to-port="3" />
		<edge from-layer="1942" from-port="0" to-layer="1943" to-port="4" />
		<edge from-layer="1943" from-port="5" to-layer="1944" to-port="1" />
		<edge from-layer="1944" from-port="2" to-layer="1945" to-port="0" />
		<edge from-layer="1945" from-port="1" to-layer="1950" to-port="0" />
		<edge from-layer="1946" from-port="0" to-layer="1950" to-port="1" />
		<edge from-layer="1947" from-port="0" to-layer="1950" to-port="2" />
		<edge from-layer="1948" from-port="0" to-layer="1950" to-port="3" />
		<edge from-layer="1949" from-port="0" to-layer="1950" to-port="4" />
		<edge from-layer="1950" from-port="5" to-layer="1955" to-port="0" />
		<edge from-layer="1951" from-port="0" to-layer="1952" to-port="0" />
		<edge from-layer="1952" from-port="1" to-layer="1954" to-port="0" />
		<edge from-layer="1953" from-port="0" to-layer="1954" to-port="1" />
		<edge from-layer="1954" from-port="2" to-layer="1955" to-port="1" />
		<edge from-layer="1955" from-port="2" to-layer="1960" to-port="0" />
		<edge from-layer="1956" from-port="0" to-layer="1960" to-port="1" />
		<edge from-layer="1957" from-port="0" to-layer="1960" to-port="2" />
		<edge from-layer="1958" from-port="0" to-layer="1960" to-port="3" />
		<edge from-layer="1959" from-port="0" to-layer="1960" to-port="4" />
		<edge from-layer="1960" from-port="5" to-layer="1961" to-port="0" />
		<edge from-layer="1961" from-port="2" to-layer="1966" to-port="0" />
		<edge from-layer="1962" from-port="0" to-layer="1963" to-port="0" />
		<edge from-layer="1963" from-port="1" to-layer="1965" to-port="0" />
		<edge from-layer="1964" from-port="0" to-layer="1965" to-port="1" />
		<edge from-layer="1965" from-port="2" to-layer="1966" to-port="1" />
		<edge from-layer="1966" from-port="2" to-layer="1971" to-port="0" />
		<edge from-layer="1967" from-port="0" to-layer="1971" to-port="1" />
		<edge from-layer="1968" from-port="0" to-layer="1971" to-port="2" />
		<edge from-layer="1969" from-port="0" to-layer="1971" to-port="3" />
		<edge from-layer="1970" from-port="0" to-layer="1971" to-port="4" />
		<edge from-layer="1971" from-port="5" to-layer="2015" to-port="1" />
		<edge from-layer="1971" from-port="5" to-layer="1976" to-port="0" />
		<edge from-layer="1972" from-port="0" to-layer="1973" to-port="0" />
		<edge from-layer="1973" from-port="1" to-layer="1975" to-port="0" />
		<edge from-layer="1974" from-port="0" to-layer="1975" to-port="1" />
		<edge from-layer="1975" from-port="2" to-layer="1976" to-port="1" />
		<edge from-layer="1976" from-port="2" to-layer="1987" to-port="0" />
		<edge from-layer="1976" from-port="2" to-layer="1980" to-port="0" />
		<edge from-layer="1977" from-port="0" to-layer="1986" to-port="0" />
		<edge from-layer="1977" from-port="0" to-layer="1979" to-port="0" />
		<edge from-layer="1978" from-port="0" to-layer="1984" to-port="0" />
		<edge from-layer="1978" from-port="0" to-layer="1985" to-port="0" />
		<edge from-layer="1979" from-port="1" to-layer="1985" to-port="1" />
		<edge from-layer="1980" from-port="1" to-layer="1981" to-port="0" />
		<edge from-layer="1981" from-port="1" to-layer="1983" to-port="0" />
		<edge from-layer="1982" from-port="0" to-layer="1983" to-port="1" />
		<edge from-layer="1983" from-port="2" to-layer="1984" to-port="1" />
		<edge from-layer="1984" from-port="2" to-layer="1985" to-port="2" />
		<edge from-layer="1985" from-port="3" to-layer="1986" to-port="1" />
		<edge from-layer="1986" from-port="2" to-layer="1987" to-port="1" />
		<edge from-layer="1987" from-port="2" to-layer="1988" to-port="0" />
		<edge from-layer="1988" from-port="1" to-layer="1993" to-port="0" />
		<edge from-layer="1989" from-port="0" to-layer="1993" to-port="1" />
		<edge from-layer="1990" from-port="0" to-layer="1993" to-port="2" />
		<edge from-layer="1991" from-port="0" to-layer="1993" to-port="3" />
		<edge from-layer="1992" from-port="0" to-layer="1993" to-port="4" />
		<edge from-layer="1993" from-port="5" to-layer="1998" to-port="0" />
		<edge from-layer="1994" from-port="0" to-layer="1995" to-port="0" />
		<edge from-layer="1995" from-port="1" to-layer="1997" to-port="0" />
		<edge from-layer="1996" from-port="0" to-layer="1997" to-port="1" />
		<edge from-layer="1997" from-port="2" to-layer="1998" to-port="1" />
		<edge from-layer="1998" from-port="2" to-layer="2002" to-port="0" />
		<edge from-layer="1998" from-port="2" to-layer="2009" to-port="0" />
		<edge from-layer="1999" from-port="0" to-layer="2001" to-port="0" />
		<edge from-layer="1999" from-port="0" to-layer="2008" to-port="0" />
		<edge from-layer="2000" from-port="0" to-layer="2006" to-port="0" />
		<edge from-layer="2000" from-port="0" to-layer="2007" to-port="0" />
		<edge from-layer="2001" from-port="1" to-layer="2007" to-port="1" />
		<edge from-layer="2002" from-port="1" to-layer="2003" to-port="0" />
		<edge from-layer="2003" from-port="1" to-layer="2005" to-port="0" />
		<edge from-layer="2004" from-port="0" to-layer="2005" to-port="1" />
		<edge from-layer="2005" from-port="2" to-layer="2006" to-port="1" />
		<edge from-layer="2006" from-port="2" to-layer="2007" to-port="2" />
		<edge from-layer="2007" from-port="3" to-layer="2008" to-port="1" />
		<edge from-layer="2008" from-port="2" to-layer="2009" to-port="1" />
		<edge from-layer="2009" from-port="2" to-layer="2014" to-port="0" />
		<edge from-layer="2010" from-port="0" to-layer="2014" to-port="1" />
		<edge from-layer="2011" from-port="0" to-layer="2014" to-port="2" />
		<edge from-layer="2012" from-port="0" to-layer="2014" to-port="3" />
		<edge from-layer="2013" from-port="0" to-layer="2014" to-port="4" />
		<edge from-layer="2014" from-port="5" to-layer="2015" to-port="0" />
		<edge from-layer="2015" from-port="2" to-layer="2016" to-port="0" />
		<edge from-layer="2016" from-port="1" to-layer="2021" to-port="0" />
		<edge from-layer="2017" from-port="0" to-layer="2021" to-port="1" />
		<edge from-layer="2018" from-port="0" to-layer="2021" to-port="2" />
		<edge from-layer="2019" from-port="0" to-layer="2021" to-port="3" />
		<edge from-layer="2020" from-port="0" to-layer="2021" to-port="4" />
		<edge from-layer="2021" from-port="5" to-layer="2026" to-port="0" />
		<edge from-layer="2022" from-port="0" to-layer="2023" to-port="0" />
		<edge from-layer="2023" from-port="1" to-layer="2025" to-port="0" />
		<edge from-layer="2024" from-port="0" to-layer="2025" to-port="1" />
		<edge from-layer="2025" from-port="2" to-layer="2026" to-port="1" />
		<edge from-layer="2026" from-port="2" to-layer="2031" to-port="0" />
		<edge from-layer="2027" from-port="0" to-layer="2031" to-port="1" />
		<edge from-layer="2028" from-port="0" to-layer="2031" to-port="2" />
		<edge from-layer="2029" from-port="0" to-layer="2031" to-port="3" />
		<edge from-layer="2030" from-port="0" to-layer="2031" to-port="4" />
		<edge from-layer="2031" from-port="5" to-layer="2032" to-port="0" />
		<edge from-layer="2032" from-port="2" to-layer="2037" to-port="0" />
		<edge from-layer="2033" from-port="0" to-layer="2034" to-port="0" />
		<edge from-layer="2034" from-port="1" to-layer="2036" to-port="0" />
		<edge from-layer="2035" from-port="0" to-layer="2036" to-port="1" />
		<edge from-layer="2036" from-port="2" to-layer="2037" to-port="1" />
		<edge from-layer="2037" from-port="2" to-layer="2042" to-port="0" />
		<edge from-layer="2038" from-port="0" to-layer="2042" to-port="1" />
		<edge from-layer="2039" from-port="0" to-layer="2042" to-port="2" />
		<edge from-layer="2040" from-port="0" to-layer="2042" to-port="3" />
		<edge from-layer="2041" from-port="0" to-layer="2042" to-port="4" />
		<edge from-layer="2042" from-port="5" to-layer="2047" to-port="0" />
		<edge from-layer="2042" from-port="5" to-layer="2086" to-port="1" />
		<edge from-layer="2043" from-port="0" to-layer="2044" to-port="0" />
		<edge from-layer="2044" from-port="1" to-layer="2046" to-port="0" />
		<edge from-layer="2045" from-port="0" to-layer="2046" to-port="1" />
		<edge from-layer="2046" from-port="2" to-layer="2047" to-port="1" />
		<edge from-layer="2047" from-port="2" to-layer="2051" to-port="0" />
		<edge from-layer="2047" from-port="2" to-layer="2058" to-port="0" />
		<edge from-layer="2048" from-port="0" to-layer="2050" to-port="0" />
		<edge from-layer="2048" from-port="0" to-layer="2057" to-port="0" />
		<edge from-layer="2049" from-port="0" to-layer="2055" to-port="0" />
		<edge from-layer="2049" from-port="0" to-layer="2056" to-port="0" />
		<edge from-layer="2050" from-port="1" to-layer="2056" to-port="1" />
		<edge from-layer="2051" from-port="1" to-layer="2052" to-port="0" />
		<edge from-layer="2052" from-port="1" to-layer="2054" to-port="0" />
		<edge from-layer="2053" from-port="0" to-layer="2054" to-port="1" />
		<edge from-layer="2054" from-port="2" to-layer="2055" to-port="1" />
		<edge from-layer="2055" from-port="2" to-layer="2056" to-port="2" />
		<edge from-layer="2056" from-port="3" to-layer="2057" to-port="1" />
		<edge from-layer="2057" from-port="2" to-layer="2058" to-port="1" />
		<edge from-layer="2058" from-port="2" to-layer="2059" to-port="0" />
		<edge from-layer="2059" from-port="1" to-layer="2064" to-port="0" />
		<edge from-layer="2060" from-port="0" to-layer="2064" to-port="1" />
		<edge from-layer="2061" from-port="0" to-layer="2064" to-port="2" />
		<edge from-layer="2062" from-port="0" to-layer="2064" to-port="3" />
		<edge from-layer="2063" from-port="0" to-layer="2064" to-port="4" />
		<edge from-layer="2064" from-port="5" to-layer="2069" to-port="0" />
		<edge from-layer="2065" from-port="0" to-layer="2066" to-port="0" />
		<edge from-layer="2066" from-port="1" to-layer="2068" to-port="0" />
		<edge from-layer="2067" from-port="0" to-layer="2068" to-port="1" />
		<edge from-layer="2068" from-port="2" to-layer="2069" to-port="1" />
		<edge from-layer="2069" from-port="2" to-layer="2073" to-port="0" />
		<edge from-layer="2069" from-port="2" to-layer="2080" to-port="0" />
		<edge from-layer="2070" from-port="0" to-layer="2072" to-port="0" />
		<edge from-layer="2070" from-port="0" to-layer="2079" to-port="0" />
		<edge from-layer="2071" from-port="0" to-layer="2077" to-port="0" />
		<edge from-layer="2071" from-port="0" to-layer="2078" to-port="0" />
		<edge from-layer="2072" from-port="1" to-layer="2078" to-port="1" />
		<edge from-layer="2073" from-port="1" to-layer="2074" to-port="0" />
		<edge from-layer="2074" from-port="1" to-layer="2076" to-port="0" />
		<edge from-layer="2075" from-port="0" to-layer="2076" to-port="1" />
		<edge from-layer="2076" from-port="2" to-layer="2077" to-port="1" />
		<edge from-layer="2077" from-port="2" to-layer="2078" to-port="2" />
		<edge from-layer="2078" from-port="3" to-layer="2079" to-port="1" />
		<edge from-layer="2079" from-port="2" to-layer="2080" to-port="1" />
		<edge from-layer="2080" from-port="2" to-layer="2085" to-port="0" />
		<edge from-layer="2081" from-port="0" to-layer="2085" to-port="1" />
		<edge from-layer="2082" from-port="0" to-layer="2085" to-port="2" />
		<edge from-layer="2083" from-port="0" to-layer="2085" to-port="3" />
		<edge from-layer="2084" from-port="0" to-layer="2085" to-port="4" />
		<edge from-layer="2085" from-port="5" to-layer="2086" to-port="0" />
		<edge from-layer="2086" from-port="2" to-layer="2087" to-port="0" />
		<edge from-layer="2087" from-port="1" to-layer="2089" to-port="0" />
		<edge from-layer="2088" from-port="0" to-layer="2089" to-port="1" />
		<edge from-layer="2089" from-port="2" to-layer="2094" to-port="0" />
		<edge from-layer="2090" from-port="0" to-layer="2094" to-port="1" />
		<edge from-layer="2091" from-port="0" to-layer="2094" to-port="2" />
		<edge from-layer="2092" from-port="0" to-layer="2094" to-port="3" />
		<edge from-layer="2093" from-port="0" to-layer="2094" to-port="4" />
		<edge from-layer="2094" from-port="5" to-layer="2095" to-port="0" />
		<edge from-layer="2094" from-port="5" to-layer="2119" to-port="0" />
		<edge from-layer="2095" from-port="1" to-layer="2117" to-port="0" />
		<edge from-layer="2095" from-port="1" to-layer="2106" to-port="0" />
		<edge from-layer="2096" from-port="0" to-layer="2103" to-port="0" />
		<edge from-layer="2096" from-port="0" to-layer="2106" to-port="1" />
		<edge from-layer="2097" from-port="0" to-layer="2099" to-port="0" />
		<edge from-layer="2098" from-port="0" to-layer="2099" to-port="1" />
		<edge from-layer="2099" from-port="2" to-layer="2101" to-port="0" />
		<edge from-layer="2099" from-port="2" to-layer="2109" to-port="0" />
		<edge from-layer="2100" from-port="0" to-layer="2101" to-port="1" />
		<edge from-layer="2101" from-port="2" to-layer="2106" to-port="2" />
		<edge from-layer="2102" from-port="0" to-layer="2104" to-port="0" />
		<edge from-layer="2103" from-port="1" to-layer="2104" to-port="1" />
		<edge from-layer="2104" from-port="2" to-layer="2106" to-port="3" />
		<edge from-layer="2105" from-port="0" to-layer="2106" to-port="4" />
		<edge from-layer="2106" from-port="5" to-layer="2118" to-port="0" />
		<edge from-layer="2107" from-port="0" to-layer="2118" to-port="1" />
		<edge from-layer="2108" from-port="0" to-layer="2109" to-port="1" />
		<edge from-layer="2109" from-port="2" to-layer="2111" to-port="0" />
		<edge from-layer="2110" from-port="0" to-layer="2111" to-port="1" />
		<edge from-layer="2111" from-port="2" to-layer="2114" to-port="0" />
		<edge from-layer="2111" from-port="2" to-layer="2117" to-port="1" />
		<edge from-layer="2112" from-port="0" to-layer="2117" to-port="2" />
		<edge from-layer="2113" from-port="0" to-layer="2115" to-port="0" />
		<edge from-layer="2114" from-port="1" to-layer="2115" to-port="1" />
		<edge from-layer="2115" from-port="2" to-layer="2117" to-port="3" />
		<edge from-layer="2116" from-port="0" to-layer="2117" to-port="4" />
		<edge from-layer="2117" from-port="5" to-layer="2118" to-port="2" />
		<edge from-layer="2118" from-port="3" to-layer="2119" to-port="1" />
		<edge from-layer="2119" from-port="2" to-layer="2121" to-port="0" />
		<edge from-layer="2120" from-port="0" to-layer="2121" to-port="1" />
		<edge from-layer="2121" from-port="2" to-layer="2132" to-port="0" />
		<edge from-layer="2121" from-port="2" to-layer="2122" to-port="0" />
		<edge from-layer="2122" from-port="1" to-layer="2129" to-port="0" />
		<edge from-layer="2123" from-port="0" to-layer="2126" to-port="0" />
		<edge from-layer="2123" from-port="0" to-layer="2129" to-port="1" />
		<edge from-layer="2124" from-port="0" to-layer="2129" to-port="2" />
		<edge from-layer="2125" from-port="0" to-layer="2127" to-port="0" />
		<edge from-layer="2126" from-port="1" to-layer="2127" to-port="1" />
		<edge from-layer="2127" from-port="2" to-layer="2129" to-port="3" />
		<edge from-layer="2128" from-port="0" to-layer="2129" to-port="4" />
		<edge from-layer="2129" from-port="5" to-layer="2131" to-port="0" />
		<edge from-layer="2130" from-port="0" to-layer="2131" to-port="1" />
		<edge from-layer="2131" from-port="2" to-layer="2132" to-port="1" />
		<edge from-layer="2132" from-port="2" to-layer="2133" to-port="0" />
		<edge from-layer="2132" from-port="2" to-layer="2150" to-port="0" />
		<edge from-layer="2133" from-port="1" to-layer="2148" to-port="0" />
		<edge from-layer="2133" from-port="1" to-layer="2140" to-port="0" />
		<edge from-layer="2134" from-port="0" to-layer="2137" to-port="0" />
		<edge from-layer="2134" from-port="0" to-layer="2140" to-port="1" />
		<edge from-layer="2135" from-port="0" to-layer="2140" to-port="2" />
		<edge from-layer="2136" from-port="0" to-layer="2138" to-port="0" />
		<edge from-layer="2137" from-port="1" to-layer="2138" to-port="1" />
		<edge from-layer="2138" from-port="2" to-layer="2140" to-port="3" />
		<edge from-layer="2139" from-port="0" to-layer="2140" to-port="4" />
		<edge from-layer="2140" from-port="5" to-layer="2149" to-port="0" />
		<edge from-layer="2141" from-port="0" to-layer="2149" to-port="1" />
		<edge from-layer="2142" from-port="0" to-layer="2145" to-port="0" />
		<edge from-layer="2142" from-port="0" to-layer="2148" to-port="1" />
		<edge from-layer="2143" from-port="0" to-layer="2148" to-port="2" />
		<edge from-layer="2144" from-port="0" to-layer="2146" to-port="0" />
		<edge from-layer="2145" from-port="1" to-layer="2146" to-port="1" />
		<edge from-layer="2146" from-port="2" to-layer="2148" to-port="3" />
		<edge from-layer="2147" from-port="0" to-layer="2148" to-port="4" />
		<edge from-layer="2148" from-port="5" to-layer="2149" to-port="2" />
		<edge from-layer="2149" from-port="3" to-layer="2150" to-port="1" />
		<edge from-layer="2150" from-port="2" to-layer="2151" to-port="0" />
		<edge from-layer="2150" from-port="2" to-layer="2168" to-port="0" />
		<edge from-layer="2151" from-port="1" to-layer="2158" to-port="0" />
		<edge from-layer="2151" from-port="1" to-layer="2166" to-port="0" />
		<edge from-layer="2152" from-port="0" to-layer="2155" to-port="0" />
		<edge from-layer="2152" from-port="0" to-layer="2158" to-port="1" />
		<edge from-layer="2153" from-port="0" to-layer="2158" to-port="2" />
		<edge from-layer="2154" from-port="0" to-layer="2156" to-port="0" />
		<edge from-layer="2155" from-port="1" to-layer="2156" to-port="1" />
		<edge from-layer="2156" from-port="2" to-layer="2158" to-port="3" />
		<edge from-layer="2157" from-port="0" to-layer="2158" to-port="4" />
		<edge from-layer="2158" from-port="5" to-layer="2167" to-port="0" />
		<edge from-layer="2159" from-port="0" to-layer="2167" to-port="1" />
		<edge from-layer="2160" from-port="0" to-layer="2166" to-port="1" />
		<edge from-layer="2160" from-port="0" to-layer="2163" to-port="0" />
		<edge from-layer="2161" from-port="0" to-layer="2166" to-port="2" />
		<edge from-layer="2162" from-port="0" to-layer="2164" to-port="0" />
		<edge from-layer="2163" from-port="1" to-layer="2164" to-port="1" />
		<edge from-layer="2164" from-port="2" to-layer="2166" to-port="3" />
		<edge from-layer="2165" from-port="0" to-layer="2166" to-port="4" />
		<edge from-layer="2166" from-port="5" to-layer="2167" to-port="2" />
		<edge from-layer="2167" from-port="3" to-layer="2168" to-port="1" />
		<edge from-layer="2168" from-port="2" to-layer="2192" to-port="0" />
		<edge from-layer="2169" from-port="0" to-layer="2170" to-port="1" />
		<edge from-layer="2170" from-port="2" to-layer="2174" to-port="0" />
		<edge from-layer="2170" from-port="2" to-layer="2181" to-port="0" />
		<edge from-layer="2171" from-port="0" to-layer="2173" to-port="0" />
		<edge from-layer="2171" from-port="0" to-layer="2180" to-port="0" />
		<edge from-layer="2172" from-port="0" to-layer="2179" to-port="0" />
		<edge from-layer="2172" from-port="0" to-layer="2178" to-port="0" />
		<edge from-layer="2173" from-port="1" to-layer="2179" to-port="1" />
		<edge from-layer="2174" from-port="1" to-layer="2175" to-port="0" />
		<edge from-layer="2175" from-port="1" to-layer="2177" to-port="0" />
		<edge from-layer="2176" from-port="0" to-layer="2177" to-port="1" />
		<edge from-layer="2177" from-port="2" to-layer="2178" to-port="1" />
		<edge from-layer="2178" from-port="2" to-layer="2179" to-port="2" />
		<edge from-layer="2179" from-port="3" to-layer="2180" to-port="1" />
		<edge from-layer="2180" from-port="2" to-layer="2181" to-port="1" />
		<edge from-layer="2181" from-port="2" to-layer="2182" to-port="0" />
		<edge from-layer="2182" from-port="1" to-layer="2184" to-port="0" />
		<edge from-layer="2183" from-port="0" to-layer="2184" to-port="1" />
		<edge from-layer="2184" from-port="2" to-layer="2186" to-port="0" />
		<edge from-layer="2185" from-port="0" to-layer="2186" to-port="1" />
		<edge from-layer="2186" from-port="2" to-layer="2191" to-port="0" />
		<edge from-layer="2187" from-port="0" to-layer="2191" to-port="1" />
		<edge from-layer="2188" from-port="0" to-layer="2191" to-port="2" />
		<edge from-layer="2189" from-port="0" to-layer="2191" to-port="3" />
		<edge from-layer="2190" from-port="0" to-layer="2191" to-port="4" />
		<edge from-layer="2191" from-port="5" to-layer="2192" to-port="1" />
		<edge from-layer="2192" from-port="2" to-layer="2193" to-port="0" />
	</edges>
	<rt_info>
		<info name="OpenVINO Runtime" value="2026.5.1-23908-ab249a03430-releases/2026/5.1" />
		<framework>
			<dsm.auto_min_scale value="0.5" />
			<dsm.color_order value="BGR" />
			<dsm.format_version value="1" />
			<dsm.graph value="initial" />
			<dsm.input_range value="0..255" />
			<dsm.matchability_lowpass value="1" />
			<dsm.max_disparity value="192" />
			<dsm.memory value="{&quot;cpu-fp32&quot;: {&quot;bytes_per_px&quot;: 721.2, &quot;fixed_bytes&quot;: 58259011, &quot;phases&quot;: {&quot;held&quot;: {&quot;bytes_per_px&quot;: 39.0, &quot;fixed_bytes&quot;: 6140616}, &quot;match&quot;: {&quot;bytes_per_px&quot;: 461.1, &quot;fixed_bytes&quot;: 0}, &quot;other&quot;: {&quot;bytes_per_px&quot;: 785.8, &quot;fixed_bytes&quot;: 22876338}}}, &quot;openvino-bf16&quot;: {&quot;bytes_per_px&quot;: 1157.8, &quot;fixed_bytes&quot;: 167070319, &quot;phases&quot;: {&quot;held&quot;: {&quot;bytes_per_px&quot;: 212.8, &quot;fixed_bytes&quot;: 202866154}, &quot;match&quot;: {&quot;bytes_per_px&quot;: 251.1, &quot;fixed_bytes&quot;: 820447}, &quot;other&quot;: {&quot;bytes_per_px&quot;: 642.9, &quot;fixed_bytes&quot;: 202092188}}}, &quot;openvino-fp32&quot;: {&quot;bytes_per_px&quot;: 1323.5, &quot;fixed_bytes&quot;: 184539403, &quot;phases&quot;: {&quot;held&quot;: {&quot;bytes_per_px&quot;: 193.0, &quot;fixed_bytes&quot;: 231651773}, &quot;match&quot;: {&quot;bytes_per_px&quot;: 244.7, &quot;fixed_bytes&quot;: 35974}, &quot;other&quot;: {&quot;bytes_per_px&quot;: 626.9, &quot;fixed_bytes&quot;: 228556622}}}}" />
			<dsm.normalisation value="(x/256 - mean_bgr(0.406, 0.456, 0.485)) / (std_bgr(0.225, 0.224, 0.229) + 1e-08)" />
			<dsm.refine_iterations value="24" />
			<dsm.softargmin_window value="12" />
			<dsm.stride value="32" />
			<dsm.subbin_table value="" />
			<dsm.variant value="dsm-fast" />
		</framework>
		<nncf>
			<friendly_names_were_updated value="True" />
			<quantization>
				<advanced_parameters value="{'overflow_fix': 'enable', 'quantize_outputs': False, 'inplace_statistics': True, 'disable_channel_alignment': True, 'disable_bias_correction': False, 'batchwise_statistics': None, 'activations_quantization_params': None, 'weights_quantization_params': None, 'quantizer_propagation_rule': '3', 'activations_range_estimator_params': {'min': {'statistics_type': None, 'aggregator_type': None, 'clipping_value': None, 'quantile_outlier_prob': 0.0001}, 'max': {'statistics_type': None, 'aggregator_type': None, 'clipping_value': None, 'quantile_outlier_prob': 0.0001}}, 'weights_range_estimator_params': {'min': {'statistics_type': None, 'aggregator_type': None, 'clipping_value': None, 'quantile_outlier_prob': 0.0001}, 'max': {'statistics_type': None, 'aggregator_type': None, 'clipping_value': None, 'quantile_outlier_prob': 0.0001}}, 'bias_correction_params': {'apply_for_all_nodes': False, 'threshold': None}, 'smooth_quant_alphas': {'convolution': -1, 'matmul': 0.95}, 'smooth_quant_alpha': None, 'backend_params': {}}" />
				<fast_bias_correction value="True" />
				<ignored_scope>
					<patterns value="['.*/features/.*', '.*/regularizer/head/.*', '.*/regularizer/fine/.*']" />
				</ignored_scope>
				<model_type value="None" />
				<preset value="mixed" />
				<subset_size value="48" />
				<target_device value="ANY" />
			</quantization>
			<version value="3.4.0" />
		</nncf>
	</rt_info>
</net>
