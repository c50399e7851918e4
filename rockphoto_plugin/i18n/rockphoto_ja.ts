<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP" sourcelanguage="en">
    <context>
        <name>AdjustAlgorithm</name>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="69" />
            <source>Bundle adjustment</source>
            <translation>バンドル調整</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="72" />
            <source>Photogrammetry</source>
            <translation>写真測量</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="94" />
            <source>Cameras file (CSV)</source>
            <translation>カメラファイル (CSV)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="96" />
            <source>Images file (CSV)</source>
            <translation>画像ファイル (CSV)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="98" />
            <source>Image observations file (CSV)</source>
            <translation>画像観測ファイル (CSV)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="100" />
            <source>Scale bars file (CSV)</source>
            <translation>スケールバーファイル (CSV)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="103" />
            <source>Control points file (CSV)</source>
            <translation>基準点ファイル (CSV)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="106" />
            <source>Datum</source>
            <translation>座標系の基準 (データム)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="108" />
            <source>Free interior parameters</source>
            <translation>推定する内部標定要素</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="110" />
            <source>A-priori image sigma (px)</source>
            <translation>画像座標の事前標準偏差 (px)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="115" />
            <source>Open the adjusted points as a layer</source>
            <translation>調整済みの点をレイヤとして開く</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="118" />
            <source>Output folder</source>
            <translation>出力フォルダ</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="121" />
            <source>Sigma naught</source>
            <translation>単位重みの標準偏差 σ0</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="122" />
            <source>Sigma naught (px)</source>
            <translation>単位重みの標準偏差 σ0 (px)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="124" />
            <source>RMS of residuals (px)</source>
            <translation>残差の RMS (px)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="125" />
            <source>Mean point sigma XYZ (m)</source>
            <translation>点の平均標準偏差 XYZ (m)</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="147" />
            <source>Invalid datum index: {}</source>
            <translation>無効なデータム番号です: {}</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="155" />
            <source>No output folder given</source>
            <translation>出力フォルダが指定されていません</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="158" />
            <source>Datum: {}; free interior parameters: {}</source>
            <translation>データム: {}、推定する内部標定要素: {}</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="199" />
            <source>RockPhoto points</source>
            <translation>RockPhoto 点</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="196" />
            <source>Could not open {} as a layer</source>
            <translation>{} をレイヤとして開けませんでした</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="78" />
            <source>Adjusts one epoch of target photographs by a self-calibrating bundle adjustment and writes points.csv, points_cov.csv, cameras.csv, images.csv, residuals.csv and summary.json into the output folder.</source>
            <translation>1 回分 (1 エポック) のターゲット写真をセルフキャリブレーション付きバンドル調整で解き、points.csv、points_cov.csv、cameras.csv、images.csv、residuals.csv、summary.json を出力フォルダに書き出します。</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="78" />
            <source>Input files are UTF-8 CSV with one header row: cameras (camera,width_px,height_px,pixel_size_mm,c_mm,...), images (image,camera,...), observations (image,target,col_px,row_px[,sigma_px]), optional scale bars (from,to,length_m,sigma_m) and control points (target,X,Y,Z,sX,sY,sZ).</source>
            <translation>入力ファイルはヘッダ行 1 行付きの UTF-8 CSV です: カメラ (camera,width_px,height_px,pixel_size_mm,c_mm,...)、画像 (image,camera,...)、観測 (image,target,col_px,row_px[,sigma_px])、任意でスケールバー (from,to,length_m,sigma_m) と基準点 (target,X,Y,Z,sX,sY,sZ)。</translation>
        </message>
        <message>
            <location filename="../processing/adjust_algorithm.py" line="78" />
            <source>Free interior parameters: a comma-separated list such as c,xp,yp,k1,k2,k3,p1,p2 (add b1,b2 for affinity), or none for a calibrated camera.</source>
            <translation>推定する内部標定要素: c,xp,yp,k1,k2,k3,p1,p2 のようなカンマ区切りの一覧 (アフィン歪みには b1,b2 を追加)。検定済みカメラでは none。</translation>
        </message>
    </context>
    <context>
        <name>PlanAlgorithm</name>
        <message>
            <location filename="../processing/plan_algorithm.py" line="34" />
            <source>Network pre-analysis (plan)</source>
            <translation>撮影計画の事前解析 (plan)</translation>
        </message>
        <message>
            <location filename="../processing/plan_algorithm.py" line="37" />
            <source>Photogrammetry</source>
            <translation>写真測量</translation>
        </message>
        <message>
            <location filename="../processing/plan_algorithm.py" line="43" />
            <source>Predicts the precision of a planned camera network before going to the site: reads a design file (JSON) and writes the expected point precisions into the output folder.</source>
            <translation>現場に行く前に、計画した撮影配置の精度を予測します: 設計ファイル (JSON) を読み込み、予想される点の精度を出力フォルダに書き出します。</translation>
        </message>
        <message>
            <location filename="../processing/plan_algorithm.py" line="50" />
            <source>Design file (JSON)</source>
            <translation>設計ファイル (JSON)</translation>
        </message>
        <message>
            <location filename="../processing/plan_algorithm.py" line="52" />
            <source>Output folder</source>
            <translation>出力フォルダ</translation>
        </message>
        <message>
            <location filename="../processing/plan_algorithm.py" line="63" />
            <source>No output folder given</source>
            <translation>出力フォルダが指定されていません</translation>
        </message>
    </context>
    <context>
        <name>RockPhotoPlugin</name>
        <message>
            <location filename="../plugin.py" line="89" />
            <source>&amp;RockPhoto</source>
            <translation>RockPhoto(&amp;R)</translation>
        </message>
        <message>
            <location filename="../plugin.py" line="91" />
            <source>RockPhoto</source>
            <translation>RockPhoto</translation>
        </message>
        <message>
            <location filename="../plugin.py" line="94" />
            <source>Bundle adjustment…</source>
            <translation>バンドル調整…</translation>
        </message>
        <message>
            <location filename="../plugin.py" line="96" />
            <source>Adjust one epoch of target photographs</source>
            <translation>1 エポックのターゲット写真を調整します</translation>
        </message>
        <message>
            <location filename="../plugin.py" line="98" />
            <source>Network pre-analysis…</source>
            <translation>撮影計画の事前解析…</translation>
        </message>
        <message>
            <location filename="../plugin.py" line="100" />
            <source>Predict the precision of a planned camera network</source>
            <translation>計画した撮影配置の精度を予測します</translation>
        </message>
    </context>
    <context>
        <name>RockPhotoProvider</name>
        <message>
            <location filename="../processing/provider.py" line="23" />
            <source>RockPhoto</source>
            <translation>RockPhoto</translation>
        </message>
        <message>
            <location filename="../processing/provider.py" line="26" />
            <source>RockPhoto close-range photogrammetry</source>
            <translation>RockPhoto 近接写真測量</translation>
        </message>
    </context>
</TS>
