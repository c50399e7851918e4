<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP" sourcelanguage="en">
<context>
    <name>AdjustAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="71"/>
        <source>Bundle adjustment</source>
        <translation>バンドル調整</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="74"/>
        <source>Photogrammetry</source>
        <translation>写真測量</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="96"/>
        <source>Cameras file (CSV)</source>
        <translation>カメラファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="98"/>
        <source>Images file (CSV)</source>
        <translation>画像ファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="100"/>
        <source>Image observations file (CSV)</source>
        <translation>画像観測ファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="102"/>
        <source>Scale bars file (CSV)</source>
        <translation>スケールバーファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="105"/>
        <source>Control points file (CSV)</source>
        <translation>基準点ファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="108"/>
        <source>Datum</source>
        <translation>座標系の基準 (データム)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="115"/>
        <source>Free interior parameters</source>
        <translation>推定する内部標定要素</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="117"/>
        <source>A-priori image sigma (px)</source>
        <translation>画像座標の事前標準偏差 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="122"/>
        <source>Open the adjusted points as a layer</source>
        <translation>調整済みの点をレイヤとして開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="125"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="128"/>
        <source>Sigma naught</source>
        <translation>単位重みの標準偏差 σ0</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="129"/>
        <source>Sigma naught (px)</source>
        <translation>単位重みの標準偏差 σ0 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="131"/>
        <source>RMS of residuals (px)</source>
        <translation>残差の RMS (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="132"/>
        <source>Mean point sigma XYZ (m)</source>
        <translation>点の平均標準偏差 XYZ (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="154"/>
        <source>Invalid datum index: {}</source>
        <translation>無効なデータム番号です: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="162"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="165"/>
        <source>Datum: {}; free interior parameters: {}</source>
        <translation>データム: {}、推定する内部標定要素: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="202"/>
        <source>RockPhoto points</source>
        <translation>RockPhoto 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="199"/>
        <source>Could not open {} as a layer</source>
        <translation>{} をレイヤとして開けませんでした</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="80"/>
        <source>Adjusts one epoch of target photographs by a self-calibrating bundle adjustment and writes points.csv, points_cov.csv, cameras.csv, images.csv, residuals.csv and summary.json into the output folder.</source>
        <translation>1 計測回分のターゲット写真をセルフキャリブレーション付きバンドル調整で解き、points.csv、points_cov.csv、cameras.csv、images.csv、residuals.csv、summary.json を出力フォルダに書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="80"/>
        <source>Input files are UTF-8 CSV with one header row: cameras (camera,width_px,height_px,pixel_size_mm,c_mm,...), images (image,camera,...), observations (image,target,col_px,row_px[,sigma_px]), optional scale bars (from,to,length_m,sigma_m) and control points (target,X,Y,Z,sX,sY,sZ).</source>
        <translation>入力ファイルはヘッダ行 1 行付きの UTF-8 CSV です: カメラ (camera,width_px,height_px,pixel_size_mm,c_mm,...)、画像 (image,camera,...)、観測 (image,target,col_px,row_px[,sigma_px])、任意でスケールバー (from,to,length_m,sigma_m) と基準点 (target,X,Y,Z,sX,sY,sZ)。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="80"/>
        <source>Free interior parameters: a comma-separated list such as c,xp,yp,k1,k2,k3,p1,p2 (add b1,b2 for affinity), or none for a calibrated camera.</source>
        <translation>推定する内部標定要素: c,xp,yp,k1,k2,k3,p1,p2 のようなカンマ区切りの一覧 (アフィン歪みには b1,b2 を追加)。検定済みカメラでは none。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="108"/>
        <source>auto (control if a control file is given)</source>
        <translation>自動（基準点ファイルがあれば基準点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="108"/>
        <source>inner constraints on the targets (G3)</source>
        <translation>ターゲットへの内部拘束（G3）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="108"/>
        <source>inner constraints on the photos and targets (G1G3)</source>
        <translation>写真とターゲットへの内部拘束（G1G3）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="108"/>
        <source>control points</source>
        <translation>基準点</translation>
    </message>
</context>
<context>
    <name>CameraDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="105"/>
        <source>Cameras of the site</source>
        <translation>現場のカメラ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="109"/>
        <source>Name</source>
        <translation>名前</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="109"/>
        <source>Width (px)</source>
        <translation>幅 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="109"/>
        <source>Height (px)</source>
        <translation>高さ (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="110"/>
        <source>Pixel size (mm)</source>
        <translation>画素寸法 (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="110"/>
        <source>c (mm)</source>
        <translation>c (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="110"/>
        <source>xp (mm)</source>
        <translation>xp (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="111"/>
        <source>yp (mm)</source>
        <translation>yp (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="120"/>
        <source>Add camera</source>
        <translation>カメラを追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="122"/>
        <source>Remove camera</source>
        <translation>カメラを削除</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="163"/>
        <source>row {}: a name and positive width, height, pixel size and c are needed</source>
        <translation>{} 行目：名前と、正の幅・高さ・画素寸法・c が必要です</translation>
    </message>
</context>
<context>
    <name>CompareAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="145"/>
        <source>Compare epochs (displacements and alert levels)</source>
        <translation>計測回比較（変位と管理レベル）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="148"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="154"/>
        <source>Aligns later epochs on the stable points of the reference epoch, tests each target&apos;s displacement, computes strain and the management level (I-IV) of the latest epoch.</source>
        <translation>後続計測回を基準計測回の不動点に合わせ、各ターゲットの変位を検定し、ひずみと最新計測回の管理レベル（I〜IV）を求めます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="154"/>
        <source>Each epoch is an adjust output folder (points.csv, points_cov.csv, summary.json). Give the later epochs in time order, one folder per line or separated by &apos;;&apos;.</source>
        <translation>各計測回はバンドル調整の出力フォルダ（points.csv、points_cov.csv、summary.json）です。後続計測回を時刻順に、1行に1フォルダまたは「;」区切りで指定してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="154"/>
        <source>Stable points: auto (all common points, unstable ones removed) or a comma-separated list such as T01,T02,T05. Without a rule file the default rules (seed Table 5.1.2) are used.</source>
        <translation>不動点：auto（共通点すべてから不安定な点を除外）または T01,T02,T05 のようなカンマ区切りの一覧。ルールファイルを指定しない場合は既定のルール（表5.1.2）を使います。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="154"/>
        <source>Multiple testing: with Holm (default) or Bonferroni the chance that any stable target of an epoch is flagged stays at the significance level; with None each target is tested at that level, so with many targets some stable target is flagged in most epochs. The minimal detectable displacement is reported at the family-wise level too.</source>
        <translation>多重検定：Holm（既定）または Bonferroni では、ある計測回で不動のターゲットのどれかが誤って有意と判定される確率が有意水準以下に保たれます。「なし」では各ターゲットをその水準で個別に検定するため、ターゲットが多いとほとんどの計測回でいずれかの不動ターゲットが有意と判定されます。最小検出変位はファミリー全体の水準でも出力されます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="154"/>
        <source>Writes displacements.csv, alignment.json, strain.csv, alerts.json and, for dated epochs, velocity.csv. The optional point layer holds the displacements at the reference position (X, Y of the face view).</source>
        <translation>displacements.csv、alignment.json、strain.csv、alerts.json と、日時付きの計測回では velocity.csv を書き出します。任意のポイントレイヤには基準位置（正面図の X, Y）での変位が入ります。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="175"/>
        <source>Reference epoch folder</source>
        <translation>基準計測回フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="178"/>
        <source>Later epoch folders (one per line or separated by &apos;;&apos;)</source>
        <translation>後続計測回フォルダ（1行に1つ、または「;」区切り）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="181"/>
        <source>Stable points (auto or T01,T02,...)</source>
        <translation>不動点（auto または T01,T02,...）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="184"/>
        <source>Rule file (JSON)</source>
        <translation>ルールファイル (JSON)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="186"/>
        <source>Significance level</source>
        <translation>有意水準</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="190"/>
        <source>Multiple-testing control over the targets</source>
        <translation>ターゲット間の多重検定の制御</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="190"/>
        <source>Holm (family-wise)</source>
        <translation>Holm（ファミリーワイズ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="190"/>
        <source>Bonferroni (family-wise)</source>
        <translation>Bonferroni（ファミリーワイズ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="190"/>
        <source>None (each target at the significance level)</source>
        <translation>なし（各ターゲットを有意水準で個別に検定）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="195"/>
        <source>Power for the minimal detectable displacement</source>
        <translation>最小検出変位の検出力</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="199"/>
        <source>Test</source>
        <translation>検定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="201"/>
        <source>Transformation between epochs</source>
        <translation>計測回間の座標変換</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="205"/>
        <source>True azimuth of -Z (into the face), degrees</source>
        <translation>-Z（斜面の奥向き）の真方位（度）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="209"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="211"/>
        <source>Displacements (face view X, Y)</source>
        <translation>変位（正面図 X, Y）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="215"/>
        <source>Overall level</source>
        <translation>全体の管理レベル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="216"/>
        <source>Overall state</source>
        <translation>全体の状態</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="217"/>
        <source>Latest epoch</source>
        <translation>最新計測回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="218"/>
        <source>Targets with a significant displacement (latest epoch)</source>
        <translation>有意な変位のあるターゲット数（最新計測回）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="232"/>
        <source>Give at least one later epoch folder</source>
        <translation>後続計測回フォルダを1つ以上指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="243"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="252"/>
        <source>Reading epoch {}</source>
        <translation>計測回 {} を読み込み中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="256"/>
        <source>Aligning epochs and testing displacements</source>
        <translation>計測回の位置合わせと変位の検定中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="261"/>
        <source>Writing results</source>
        <translation>結果を書き出し中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="271"/>
        <source>{} epoch(s); latest {}: {} significant target(s); overall level {} ({})</source>
        <translation>計測回 {} 回；最新 {}：有意なターゲット {} 点；全体の管理レベル {}（{}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="289"/>
        <source>Writing the displacement layer</source>
        <translation>変位レイヤを書き出し中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="201"/>
        <source>automatic</source>
        <translation>自動</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="201"/>
        <source>rigid</source>
        <translation>剛体変換</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="201"/>
        <source>similarity</source>
        <translation>相似変換</translation>
    </message>
</context>
<context>
    <name>DetectAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="75"/>
        <source>Detect targets in photos</source>
        <translation>写真からターゲットを検出</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="78"/>
        <source>Photogrammetry</source>
        <translation>写真測量</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="84"/>
        <source>Detects circular targets in photos, decodes coded targets and writes the image observations file (image,target,col_px,row_px,sigma_px,diameter_px,kind) for the bundle adjustment.</source>
        <translation>写真から円形ターゲットを検出してコードターゲットを読み取り、バンドル調整用の画像観測ファイル（image,target,col_px,row_px,sigma_px,diameter_px,kind）を書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="95"/>
        <source>Images file (CSV) or one photo</source>
        <translation>画像ファイル (CSV) または写真1枚</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="95"/>
        <source>Image lists and photos (*.csv *.jpg *.jpeg *.png *.tif *.tiff);;All files (*.*)</source>
        <translation>画像一覧と写真 (*.csv *.jpg *.jpeg *.png *.tif *.tiff);;すべてのファイル (*.*)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="99"/>
        <source>Target polarity</source>
        <translation>ターゲットの明暗</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="105"/>
        <source>Coded target families</source>
        <translation>コードターゲットの種類</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="107"/>
        <source>Minimum target diameter (px)</source>
        <translation>ターゲットの最小直径 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="110"/>
        <source>Maximum target diameter (px)</source>
        <translation>ターゲットの最大直径 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="113"/>
        <source>Target centre</source>
        <translation>ターゲット中心の求め方</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="115"/>
        <source>Image observations file (CSV)</source>
        <translation>画像観測ファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="115"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV ファイル (*.csv)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="118"/>
        <source>Image observations</source>
        <translation>画像観測数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="120"/>
        <source>Coded observations</source>
        <translation>コード付き観測数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="121"/>
        <source>Photos skipped</source>
        <translation>飛ばした写真の数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="129"/>
        <source>No output file given</source>
        <translation>出力ファイルが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="139"/>
        <source>Detecting targets</source>
        <translation>ターゲットを検出中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="102"/>
        <source>Colour band measured (green avoids lateral chromatic aberration)</source>
        <translation>計測に使う色チャンネル（緑は倍率色収差の影響を避ける）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="84"/>
        <source>Images: images.csv (image,camera,path; paths relative to its folder) or one photo. Coded families: ring12, ring14, mmvii14 (MicMac MMVII&apos;s 14-bit targets, their numbering), aruco[:DICT_4X4_50] (comma-separated) or none. Photos that cannot be read are skipped with a warning.</source>
        <translation>画像：images.csv（image,camera,path；パスはそのフォルダからの相対パス）または写真1枚。コードの種類：ring12、ring14、mmvii14（MicMac MMVII の14ビットターゲット、その番号）、aruco[:DICT_4X4_50]（カンマ区切り）または none。読み込めない写真は警告を出して飛ばします。</translation>
    </message>
</context>
<context>
    <name>EngineMessages</name>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="19"/>
        <source>target &apos;{t}&apos; is seen in one photo only and was left out</source>
        <translation>ターゲット '{t}' は1枚の写真にしか写っていないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="22"/>
        <source>photo &apos;{p}&apos; has only {n} target(s) (at least {k} needed) and was left out</source>
        <translation>写真 '{p}' のターゲットは {n} 点だけです（{k} 点以上必要）。この写真を除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="26"/>
        <source>camera &apos;{c}&apos;: parameters {a} and {b} are correlated ({r})</source>
        <translation>カメラ '{c}'：内部標定要素 {a} と {b} の相関が高い（{r}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="30"/>
        <source>the adjustment did not converge in {n} iterations</source>
        <translation>調整計算は {n} 回の反復で収束しませんでした</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="32"/>
        <source>{n} target(s) are seen under an intersection angle below {a}° (weak geometry): {names}</source>
        <translation>{n} 点のターゲットは交会角が {a}° 未満です（弱い幾何条件）：{names}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="37"/>
        <source>target &apos;{t}&apos;: its rays do not intersect (nearly parallel); it was left out</source>
        <translation>ターゲット '{t}'：光線がほぼ平行で交わらないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="43"/>
        <source>the scale rests on one scale bar, {bar}: nothing checks its length (a second bar would)</source>
        <translation>縮尺はスケールバー {bar} の1本だけで決まっています：その長さを検査するものがありません（2本目があれば検査できます）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="48"/>
        <source>scale bar {bar} disagrees with the network: adjusted {l} m, residual {v} m (w = {w}); it was rejected</source>
        <translation>スケールバー {bar} はネットワークと合いません：調整値 {l} m、残差 {v} m（w = {w}）。棄却しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="53"/>
        <source>control point &apos;{t}&apos; disagrees with the photogrammetric network and the other control points by {d} (test {x} &gt; {lim}); it was used as a tie point only</source>
        <translation>基準点 '{t}' は写真測量ネットワークおよび他の基準点と {d} 食い違います（検定量 {x} &gt; {lim}）。タイポイントとしてのみ使いました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="59"/>
        <source>the control fixes the network weakly: its geometry alone gives the targets a sigma of up to {s} m against an internal precision of {i} m; {why} — add control points that surround the targets</source>
        <translation>基準点によるネットワークの固定が弱い：基準点の配置だけでターゲットに最大 {s} m の標準偏差が生じます（内部精度は {i} m）。{why} — ターゲットを囲むように基準点を追加してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="66"/>
        <source>{n} target(s) are far less precise than the others (3D sigma more than {k} x the median {m}) and are left out of the datum and of the summary&apos;s sigma: {names}</source>
        <translation>{n} 点のターゲットは他よりはるかに精度が低く（3次元標準偏差が中央値 {m} の {k} 倍超）、データムと集計の σ から除外しました：{names}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="73"/>
        <source>control points only place the free network; they do not constrain it with datum &apos;{d}&apos;</source>
        <translation>データム '{d}' では基準点は自由網の位置決めにのみ使われ、拘束しません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="78"/>
        <source>the scale bars {bars} contradict each other ({detail}) and the data cannot tell which is wrong: check their lengths and end targets</source>
        <translation>スケールバー {bars} が互いに矛盾しています（{detail}）。どちらが誤りかデータからは判断できません：長さと両端のターゲットを確認してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="83"/>
        <source>the control points {names} lie on one line ({d}): they do not fix the rotation about it; add a control point away from that line, or use the inner-points datum with scale bars</source>
        <translation>基準点 {names} はほぼ一直線上にあります（{d}）：その直線まわりの回転が決まりません。直線から離れた基準点を追加するか、スケールバーと inner-points データムを使ってください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="40"/>
        <source>target &apos;{t}&apos; could not be intersected and was left out</source>
        <translation>ターゲット '{t}' は前方交会できなかったため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="94"/>
        <source>value missing</source>
        <translation>値がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="95"/>
        <source>&apos;{v}&apos; is not a number</source>
        <translation>'{v}' は数値ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="96"/>
        <source>&apos;{v}&apos; is not a finite number</source>
        <translation>'{v}' は有限の数値ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="98"/>
        <source>must be positive, got {v}</source>
        <translation>正の値が必要です（{v}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="100"/>
        <source>file not found</source>
        <translation>ファイルが見つかりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="101"/>
        <source>photo not found</source>
        <translation>写真が見つかりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="102"/>
        <source>not UTF-8 text ({why})</source>
        <translation>UTF-8 のテキストではありません（{why}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="104"/>
        <source>the file is empty (no header row)</source>
        <translation>ファイルが空です（見出し行がありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="106"/>
        <source>missing column(s) {cols} in the header (found: {found}); the columns must be separated by commas</source>
        <translation>見出し行に列 {cols} がありません（あった列：{found}）。列はカンマで区切ってください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="111"/>
        <source>missing column(s) {cols} in the header (found: {found})</source>
        <translation>見出し行に列 {cols} がありません（あった列：{found}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="114"/>
        <source>&apos;{n}&apos; listed twice (first on line {l})</source>
        <translation>'{n}' が2回あります（最初は {l} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="117"/>
        <source>the photo is {w}×{h} px: too small to hold a target (at least {k} px a side)</source>
        <translation>写真が {w}×{h} 画素しかなく、ターゲットを写すには小さすぎます（一辺 {k} 画素以上が必要）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="122"/>
        <source>truncated or corrupt JPEG (the data end before the end-of-image marker)</source>
        <translation>JPEG が途中で切れているか壊れています（画像終了マーカーの前でデータが終わっています）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="126"/>
        <source>cannot read the photo (not a JPEG/TIFF/PNG image, or corrupt)</source>
        <translation>写真を読み込めません（JPEG/TIFF/PNG 画像でないか、壊れています）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/engine_messages.py" line="155"/>
        <source>field &apos;{0}&apos;: </source>
        <translation>項目 '{0}'：</translation>
    </message>
</context>
<context>
    <name>EpochDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="61"/>
        <source>Edit epoch</source>
        <translation>計測回の編集</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="65"/>
        <source>e.g. 2026-10 or 1st survey</source>
        <translation>例：2026-10、第1回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="74"/>
        <source>e.g. overcast, 12 °C</source>
        <translation>例：曇り、12 °C</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="77"/>
        <source>Name:</source>
        <translation>名前：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="78"/>
        <source>Date and time:</source>
        <translation>日時：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="79"/>
        <source>Operator:</source>
        <translation>計測者：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="80"/>
        <source>Weather:</source>
        <translation>天候：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="81"/>
        <source>Notes:</source>
        <translation>備考：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="61"/>
        <source>New epoch</source>
        <translation>新しい計測回</translation>
    </message>
</context>
<context>
    <name>ExportLayersAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="68"/>
        <source>Export deformation layers (GeoPackage)</source>
        <translation>変状解析レイヤの出力（GeoPackage）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="71"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="77"/>
        <source>Writes the targets, camera stations, displacement arrows, strain triangles and total-station points of adjust (and compare) output folders as GeoPackage layers with default styles, in a projected CRS and in the face view (X along the face, Y up the dip, Z out of the face).</source>
        <translation>バンドル調整（と計測回比較）の出力フォルダから、ターゲット、撮影位置、変位ベクトル、ひずみの三角形、トータルステーションの点を、既定のスタイル付きの GeoPackage レイヤとして、投影座標系と正面図（X は法面に沿って水平、Y は傾斜方向の上向き、Z は法面の外向き）に書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="77"/>
        <source>Georeferencing: a 3D similarity (or rigid transformation) from at least 3 targets with total-station coordinates; the residual of every target and their RMS are reported and written to georef.json beside the GeoPackage, and a target that does not fit the others is named and left out.</source>
        <translation>座標変換：トータルステーション座標のある3点以上のターゲットから3次元相似変換（または剛体変換）を求めます。各ターゲットの残差とその RMS を表示し、GeoPackage と同じフォルダの georef.json に書き出します。他と合わないターゲットは名前を示して除外します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="77"/>
        <source>Total-station files: target,E,N,H or target,N,E,H are read by their labels; target,X,Y,H follows the CRS: under JGD2011 / Japan Plane Rectangular CS (EPSG:6669-6687) X is north and Y east. Heights are taken as given (no geoid conversion).</source>
        <translation>トータルステーションのファイル：target,E,N,H と target,N,E,H は列名どおりに読みます。target,X,Y,H は座標系に従い、JGD2011 / 平面直角座標系（EPSG:6669〜6687）では X が北、Y が東です。高さはファイルの値のまま使います（ジオイド変換はしません）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="77"/>
        <source>Without georeferencing only the face-view layers are written.</source>
        <translation>座標変換がない場合は正面図のレイヤだけを書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="96"/>
        <source>Epoch folders, the reference first (one per line or separated by &apos;;&apos;)</source>
        <translation>計測回フォルダ（基準計測回を先頭に、1行に1つ、または「;」区切り）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="99"/>
        <source>Compare output folder</source>
        <translation>計測回比較の出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="102"/>
        <source>Total-station coordinates for georeferencing (CSV)</source>
        <translation>座標変換用のトータルステーション座標（CSV）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="105"/>
        <source>Total-station check points (CSV)</source>
        <translation>トータルステーションの検査点（CSV）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="108"/>
        <source>Coordinate reference system</source>
        <translation>座標参照系</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="111"/>
        <source>Georeferencing transformation</source>
        <translation>座標変換の種類</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="111"/>
        <source>similarity (7 parameters)</source>
        <translation>相似変換（7パラメータ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="111"/>
        <source>rigid (6 parameters)</source>
        <translation>剛体変換（6パラメータ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="115"/>
        <source>X,Y columns of the total-station files</source>
        <translation>トータルステーションのファイルの X,Y 列</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="115"/>
        <source>by the CRS&apos;s axis order</source>
        <translation>座標系の軸の順序に従う</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="115"/>
        <source>X north, Y east</source>
        <translation>X が北、Y が東</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="115"/>
        <source>X east, Y north</source>
        <translation>X が東、Y が北</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="119"/>
        <source>Sigma of a total-station coordinate (mm)</source>
        <translation>トータルステーション座標の標準偏差（mm）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="122"/>
        <source>Arrow exaggeration (0: automatic)</source>
        <translation>矢印の拡大倍率（0：自動）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="125"/>
        <source>Error ellipses</source>
        <translation>誤差楕円</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="127"/>
        <source>Face-view layers</source>
        <translation>正面図のレイヤ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="129"/>
        <source>Open the layers when done</source>
        <translation>終了後にレイヤを開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="131"/>
        <source>GeoPackage</source>
        <translation>GeoPackage</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="133"/>
        <source>Georeferencing report</source>
        <translation>座標変換の報告</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="134"/>
        <source>Georeferencing residual RMS (mm)</source>
        <translation>座標変換の残差 RMS（mm）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="136"/>
        <source>Layers written</source>
        <translation>書き出したレイヤ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="143"/>
        <source>Give at least one epoch folder</source>
        <translation>計測回フォルダを1つ以上指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="150"/>
        <source>No output GeoPackage given</source>
        <translation>出力 GeoPackage が指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="164"/>
        <source>Georeferencing residual RMS {:.1f} mm</source>
        <translation>座標変換の残差 RMS {:.1f} mm</translation>
    </message>
</context>
<context>
    <name>ForecastAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="360"/>
        <source>Failure-time forecast (inverse velocity)</source>
        <translation>崩壊時刻予測（逆速度法）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="363"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="369"/>
        <source>Forecasts the failure time of one target by the inverse-velocity method (Fukuzono 1985) with a bootstrap prediction interval; when the series is not accelerating it refuses and gives the reason.</source>
        <translation>1つのターゲットの崩壊時刻を逆速度法（福囿 1985）で予測し、ブートストラップによる予測区間を付けます。系列が加速していない場合は予測せず、その理由を示します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="369"/>
        <source>Series: CSV with the columns time,displacement_m; time is ISO 8601 or days. The forecast times are given in the same form.</source>
        <translation>系列：列 time,displacement_m の CSV。time は ISO 8601 または日数です。予測時刻も同じ形式で出力します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="378"/>
        <source>Displacement series (CSV)</source>
        <translation>変位の時系列 (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="380"/>
        <source>Velocity over this many intervals</source>
        <translation>速度を求める区間数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="383"/>
        <source>Minimum number of points</source>
        <translation>最小点数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="386"/>
        <source>Prediction interval level</source>
        <translation>予測区間の信頼水準</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="390"/>
        <source>Bootstrap samples</source>
        <translation>ブートストラップ回数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="393"/>
        <source>Random seed</source>
        <translation>乱数シード</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="396"/>
        <source>Forecast file (JSON)</source>
        <translation>予測ファイル (JSON)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="396"/>
        <source>JSON files (*.json)</source>
        <translation>JSON ファイル (*.json)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="400"/>
        <source>Accelerating</source>
        <translation>加速中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="401"/>
        <source>Failure time</source>
        <translation>崩壊予測時刻</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="402"/>
        <source>Interval lower bound</source>
        <translation>予測区間の下限</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="403"/>
        <source>Interval upper bound</source>
        <translation>予測区間の上限</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="404"/>
        <source>Reason</source>
        <translation>理由</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="412"/>
        <source>No output file given</source>
        <translation>出力ファイルが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="419"/>
        <source>Fitting the inverse velocity</source>
        <translation>逆速度を当てはめ中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="423"/>
        <source>No forecast: {}</source>
        <translation>予測なし：{}</translation>
    </message>
</context>
<context>
    <name>JobTask</name>
    <message>
        <location filename="../rockphoto_plugin/gui/tasks.py" line="123"/>
        <source>The task ended without a result.</source>
        <translation>タスクは結果なしで終了しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/tasks.py" line="130"/>
        <source>Unexpected error ({0}): {1} — details in the RockPhoto log</source>
        <translation>予期しないエラー ({0}): {1} — 詳細は RockPhoto のログを参照</translation>
    </message>
</context>
<context>
    <name>PhotoView</name>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="176"/>
        <source>Epoch {} has no photo.</source>
        <translation>計測回 {} に写真がありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="190"/>
        <source>Targets</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="191"/>
        <source>Residuals</source>
        <translation>残差</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="212"/>
        <source>Pan and zoom</source>
        <translation>移動・ズーム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="212"/>
        <source>Pan with the mouse, zoom with the wheel or +/-</source>
        <translation>マウスで移動、ホイールまたは +/- でズーム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="214"/>
        <source>Add target</source>
        <translation>ターゲットを追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="214"/>
        <source>Click near a target: its sub-pixel centre is measured</source>
        <translation>ターゲットの近くをクリック: サブピクセル精度で中心を計測します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="216"/>
        <source>Move target</source>
        <translation>ターゲットを移動</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="216"/>
        <source>Drag a target to where it belongs</source>
        <translation>ターゲットを正しい位置へドラッグします</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="218"/>
        <source>Delete target</source>
        <translation>ターゲットを削除</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="218"/>
        <source>Click a target to delete its observation (or select it and press Delete)</source>
        <translation>クリックしたターゲットの観測を削除します (選択して Delete キーでも可)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="221"/>
        <source>Rename target</source>
        <translation>ターゲット名の変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="221"/>
        <source>Click a target to give it another id</source>
        <translation>クリックしたターゲットの ID を変更します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="223"/>
        <source>Scale bar</source>
        <translation>スケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="223"/>
        <source>Click the two end targets of a scale bar</source>
        <translation>スケールバーの両端のターゲットをクリックします</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="234"/>
        <source>Undo</source>
        <translation>元に戻す</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="236"/>
        <source>Undo (Ctrl+Z)</source>
        <translation>元に戻す (Ctrl+Z)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="237"/>
        <source>Redo</source>
        <translation>やり直し</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="239"/>
        <source>Redo (Ctrl+Shift+Z)</source>
        <translation>やり直し (Ctrl+Shift+Z)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="243"/>
        <source>Zoom in (+)</source>
        <translation>ズームイン (+)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="243"/>
        <source>Zoom out (-)</source>
        <translation>ズームアウト (-)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="243"/>
        <source>Whole photo</source>
        <translation>写真全体</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="243"/>
        <source>One photo pixel per screen pixel</source>
        <translation>写真の 1 画素を画面の 1 画素に</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="257"/>
        <source>Photo of the epoch (PageUp / PageDown)</source>
        <translation>計測回の写真 (PageUp / PageDown)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="265"/>
        <source>Residual vectors are drawn this many times longer</source>
        <translation>残差ベクトルをこの倍率で拡大して表示します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="268"/>
        <source>Snap</source>
        <translation>スナップ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="270"/>
        <source>A dragged target snaps to the centre of the target under it</source>
        <translation>ドラッグしたターゲットを下にあるターゲットの中心に合わせます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="273"/>
        <source>Photo:</source>
        <translation>写真:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="275"/>
        <source>Residuals:</source>
        <translation>残差:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="320"/>
        <source>coded</source>
        <translation>コード付き</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="320"/>
        <source>uncoded</source>
        <translation>コードなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="321"/>
        <source>clicked/edited</source>
        <translation>クリック/編集</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="321"/>
        <source>rejected</source>
        <translation>棄却</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="335"/>
        <source>No photo {} in epoch {}.</source>
        <translation>計測回 {1} に写真 {0} はありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="372"/>
        <source>Photo {} — epoch {}</source>
        <translation>写真 {} — 計測回 {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="379"/>
        <source>This photo has no file in the site.</source>
        <translation>この写真にはサイト内のファイルがありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="381"/>
        <source>Photo file not found: {}</source>
        <translation>写真ファイルが見つかりません: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="386"/>
        <source>Cannot read the photo (not a JPEG/TIFF/PNG image, or corrupt): {}</source>
        <translation>写真を読み込めません (JPEG/TIFF/PNG 画像でないか、破損しています): {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="398"/>
        <source>This is the last photo of the epoch.</source>
        <translation>計測回の最後の写真です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="398"/>
        <source>This is the first photo of the epoch.</source>
        <translation>計測回の最初の写真です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="417"/>
        <source>{} targets</source>
        <translation>ターゲット {} 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="419"/>
        <source>no adjustment run</source>
        <translation>調整計算なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="421"/>
        <source>run {}: {} rejected</source>
        <translation>計算 {}: 棄却 {} 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="451"/>
        <source>No rejected observation in this epoch&apos;s latest run.</source>
        <translation>この計測回の最新の計算に棄却された観測はありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="458"/>
        <source>Rejected: {} in photo {} (residual {:.2f} px)</source>
        <translation>棄却: 写真 {1} の {0} (残差 {2:.2f} px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="473"/>
        <source>Pan and zoom.</source>
        <translation>移動・ズーム。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="474"/>
        <source>Click near a target to measure it.</source>
        <translation>ターゲットの近くをクリックすると計測します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="475"/>
        <source>Drag a target to move it.</source>
        <translation>ターゲットをドラッグして移動します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="476"/>
        <source>Click a target to delete it.</source>
        <translation>削除するターゲットをクリックします。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="477"/>
        <source>Click a target to rename it.</source>
        <translation>名前を変更するターゲットをクリックします。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="478"/>
        <source>Click the first target of the scale bar.</source>
        <translation>スケールバーの 1 点目のターゲットをクリックします。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="495"/>
        <source>No target here.</source>
        <translation>ここにターゲットはありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="511"/>
        <source>Scale bar from {}: click its other end.</source>
        <translation>スケールバーの始点 {}: もう一方の端をクリックします。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="513"/>
        <source>Click another target for the other end.</source>
        <translation>もう一方の端には別のターゲットをクリックしてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="543"/>
        <source>Cannot measure in this photo: {}</source>
        <translation>この写真では計測できません: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="548"/>
        <source>No target found near column {:.1f}, row {:.1f}: nothing added.</source>
        <translation>列 {:.1f}、行 {:.1f} の近くにターゲットが見つかりません: 追加しませんでした。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="554"/>
        <source>This target is measured already as {}.</source>
        <translation>このターゲットは {} として計測済みです。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="558"/>
        <source>Add target {}</source>
        <translation>ターゲット {} を追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="560"/>
        <source>Added {} at column {:.2f}, row {:.2f} (σ {:.3f} px).</source>
        <translation>{} を列 {:.2f}、行 {:.2f} に追加しました (σ {:.3f} px)。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="576"/>
        <source>Move target {}</source>
        <translation>ターゲット {} を移動</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="578"/>
        <source>Moved {} to column {:.2f}, row {:.2f}.</source>
        <translation>{} を列 {:.2f}、行 {:.2f} に移動しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="585"/>
        <source>Select a target first.</source>
        <translation>先にターゲットを選択してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="591"/>
        <source>Delete target {}</source>
        <translation>ターゲット {} を削除</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="593"/>
        <source>Deleted {}.</source>
        <translation>{} を削除しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="601"/>
        <source>Rename {} to {}</source>
        <translation>{} を {} に名前変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="611"/>
        <source>Scale bar {}–{}</source>
        <translation>スケールバー {}–{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="613"/>
        <source>Scale bar {}–{}: {:.5f} m ± {:.3f} mm.</source>
        <translation>スケールバー {}–{}: {:.5f} m ± {:.3f} mm。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="655"/>
        <source>Not done: {}</source>
        <translation>実行できません: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="665"/>
        <source>Last edit: {}</source>
        <translation>最後の編集: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="692"/>
        <source>col {:.1f}  row {:.1f}</source>
        <translation>列 {:.1f}  行 {:.1f}</translation>
    </message>
</context>
<context>
    <name>PipelineAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="56"/>
        <source>Photos to coordinates (detect, match, adjust)</source>
        <translation>写真から座標へ（検出・対応付け・調整）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="59"/>
        <source>Photogrammetry</source>
        <translation>写真測量</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="65"/>
        <source>Detects and decodes the targets in the photos, finds the scale bars of the bar library by their coded targets, orients the photos from the coded targets, matches the uncoded targets across photos and runs the bundle adjustment.</source>
        <translation>写真中のターゲットを検出・解読し、コードターゲットからスケールバーライブラリのスケールバーを見つけ、コードターゲットで写真を標定し、コードなしターゲットを写真間で対応付けて、バンドル調整を実行します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="83"/>
        <source>Images file (CSV: image,camera,path)</source>
        <translation>画像ファイル（CSV: image,camera,path）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="85"/>
        <source>Cameras file (CSV)</source>
        <translation>カメラファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="87"/>
        <source>Scale bar library (CSV) [bar,from_id,to_id,length_m,sigma_m]</source>
        <translation>スケールバーライブラリ（CSV）[bar,from_id,to_id,length_m,sigma_m]</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="90"/>
        <source>Scale bars file (CSV)</source>
        <translation>スケールバーファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="92"/>
        <source>Control points file (CSV)</source>
        <translation>基準点ファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="94"/>
        <source>Target polarity</source>
        <translation>ターゲットの明暗</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="100"/>
        <source>Coded target families</source>
        <translation>コードターゲットの種類</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="102"/>
        <source>Free interior parameters</source>
        <translation>推定する内部標定要素</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="107"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="109"/>
        <source>sigma0 (px)</source>
        <translation>σ0（画素）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="110"/>
        <source>sigma XYZ (m)</source>
        <translation>sigma XYZ（m）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="111"/>
        <source>Uncoded targets matched</source>
        <translation>対応付けたコードなしターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="124"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="97"/>
        <source>Colour band measured (green avoids lateral chromatic aberration)</source>
        <translation>計測に使う色チャンネル（緑は倍率色収差の影響を避ける）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="65"/>
        <source>The perspective eccentricity of the circular targets (the centre of a target&apos;s imaged ellipse is not the image of its centre) is estimated from a first adjustment and removed before the final one.</source>
        <translation>円形ターゲットの透視偏心（写った楕円の中心はターゲット中心の像と一致しない）を最初の調整結果から推定し、最終の調整の前に補正します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="65"/>
        <source>Writes the adjust output folder plus observations.csv (with the applied correction), scalebars.csv and matching.json (matching and eccentricity statistics, warnings, the ambiguous cases left out).</source>
        <translation>調整結果フォルダに加えて observations.csv（適用した補正量を含む）、scalebars.csv、matching.json（対応付けと偏心補正の統計、警告、除外した曖昧な対応）を書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="104"/>
        <source>Correct the perspective eccentricity of the targets</source>
        <translation>ターゲットの透視偏心を補正する</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="65"/>
        <source>Coded families: ring12, ring14, mmvii14 (MicMac MMVII&apos;s 14-bit targets, their numbering), aruco[:DICT_4X4_50] (comma-separated). Once the photos are oriented, a coded target read as a wrong code (a ring partly in shadow) is found by its ray and given back to the target it images.</source>
        <translation>コードの種類：ring12、ring14、mmvii14（MicMac MMVII の14ビットターゲット、その番号）、aruco[:DICT_4X4_50]（カンマ区切り）。写真の標定後、誤ったコードとして読まれたコードターゲット（リングの一部が影になった場合など）をその光線から見つけ、実際に写っているターゲットに戻します。</translation>
    </message>
</context>
<context>
    <name>PlanAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="35"/>
        <source>Network pre-analysis (plan)</source>
        <translation>撮影計画の事前解析 (plan)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="38"/>
        <source>Photogrammetry</source>
        <translation>写真測量</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="44"/>
        <source>Predicts the precision of a planned camera network before going to the site: reads a design file (JSON) and writes the expected point precisions into the output folder.</source>
        <translation>現場に行く前に、計画した撮影配置の精度を予測します: 設計ファイル (JSON) を読み込み、予想される点の精度を出力フォルダに書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="51"/>
        <source>Design file (JSON)</source>
        <translation>設計ファイル (JSON)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="53"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="64"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
</context>
<context>
    <name>RenameDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="100"/>
        <source>Rename target</source>
        <translation>ターゲット名の変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="104"/>
        <source>Target id of {}:</source>
        <translation>{} のターゲット ID:</translation>
    </message>
</context>
<context>
    <name>ResidualPlotCanvas</name>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="116"/>
        <source>No residuals</source>
        <translation>残差なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="128"/>
        <source>rejected</source>
        <translation>棄却</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="132"/>
        <source>{} px</source>
        <translation>{} px</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="140"/>
        <source>column (px)</source>
        <translation>列 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="141"/>
        <source>row (px)</source>
        <translation>行 (px)</translation>
    </message>
</context>
<context>
    <name>ResultLayers</name>
    <message>
        <location filename="../rockphoto_plugin/gui/result_layers.py" line="22"/>
        <source>Targets of run {}</source>
        <translation>実行 {} のターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/result_layers.py" line="48"/>
        <source>Scale bars</source>
        <translation>スケールバー</translation>
    </message>
</context>
<context>
    <name>ResultsPanel</name>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="169"/>
        <source>RockPhoto results</source>
        <translation>RockPhoto 調整結果</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="178"/>
        <source>Adjustment run of this epoch</source>
        <translation>この計測回の調整実行</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="181"/>
        <source>Refresh</source>
        <translation>更新</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="194"/>
        <source>σ0</source>
        <translation>σ0</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="194"/>
        <source>σX σY σZ</source>
        <translation>σX σY σZ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="194"/>
        <source>σXYZ</source>
        <translation>σXYZ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="194"/>
        <source>RMS of residuals</source>
        <translation>残差の RMS</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="194"/>
        <source>Redundancy</source>
        <translation>冗長度</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="194"/>
        <source>Iterations</source>
        <translation>反復回数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="194"/>
        <source>Datum</source>
        <translation>データム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>Rejected</source>
        <translation>棄却</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="218"/>
        <source>Rejected observations</source>
        <translation>棄却された観測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="220"/>
        <source>w: normalised residual (data snooping); a rejected observation is left out of the adjustment.</source>
        <translation>w: 正規化残差 (データスヌーピング)。棄却された観測は調整から除外されます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="226"/>
        <source>Largest residuals (kept observations)</source>
        <translation>大きい残差 (採用された観測)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="230"/>
        <source>Double-click: show the target in its photo</source>
        <translation>ダブルクリック: 写真上でターゲットを表示</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="231"/>
        <source>Residuals</source>
        <translation>残差</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="280"/>
        <source>Photo</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="235"/>
        <source>Obs.</source>
        <translation>観測数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="235"/>
        <source>RMS (px)</source>
        <translation>RMS (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="235"/>
        <source>max |v| (px)</source>
        <translation>最大 |v| (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="240"/>
        <source>Double-click: open the photo</source>
        <translation>ダブルクリック: 写真を開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="243"/>
        <source>Residual vectors in the photo</source>
        <translation>写真上の残差ベクトル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="245"/>
        <source>Photos</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="258"/>
        <source>Camera</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="249"/>
        <source>Parameter</source>
        <translation>パラメータ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="249"/>
        <source>Value</source>
        <translation>値</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="249"/>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="249"/>
        <source>|value|/σ</source>
        <translation>|値|/σ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="249"/>
        <source>Unit</source>
        <translation>単位</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="252"/>
        <source>Parameters</source>
        <translation>パラメータ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="252"/>
        <source>Correlation</source>
        <translation>相関</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="465"/>
        <source>High correlations</source>
        <translation>高い相関</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="256"/>
        <source>Interior orientation</source>
        <translation>内部標定要素</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="262"/>
        <source>From</source>
        <translation>始点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="262"/>
        <source>To</source>
        <translation>終点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="262"/>
        <source>Length (m)</source>
        <translation>長さ (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="262"/>
        <source>Adjusted (m)</source>
        <translation>調整値 (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="262"/>
        <source>v</source>
        <translation>v</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="281"/>
        <source>w</source>
        <translation>w</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>Control point</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>dX</source>
        <translation>dX</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>dY</source>
        <translation>dY</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>dZ</source>
        <translation>dZ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>Test</source>
        <translation>検定量</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>Limit</source>
        <translation>限界値</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="499"/>
        <source>Scale bars</source>
        <translation>スケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="499"/>
        <source>Control points</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="272"/>
        <source>Checks</source>
        <translation>検査</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="277"/>
        <source>Warnings</source>
        <translation>警告</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="280"/>
        <source>Target</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="280"/>
        <source>v col (px)</source>
        <translation>v 列 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="281"/>
        <source>v row (px)</source>
        <translation>v 行 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="281"/>
        <source>|v| (px)</source>
        <translation>|v| (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="342"/>
        <source>Epoch {}</source>
        <translation>計測回 {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="343"/>
        <source>No result to show: {}</source>
        <translation>表示する結果がありません: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="347"/>
        <source>Epoch {0} — run {1}</source>
        <translation>計測回 {0} — 実行 {1}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="349"/>
        <source>Run {0} · {1}</source>
        <translation>実行 {0} · {1}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="367"/>
        <source>{0}  ({1} px)</source>
        <translation>{0}  ({1} px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="367"/>
        <source>A posteriori standard deviation of unit weight; about 1 when the a-priori image sigma was right</source>
        <translation>単位重みの事後標準偏差。事前の画像σが適切なら約 1</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="371"/>
        <source>Mean standard deviations of the target coordinates</source>
        <translation>ターゲット座標の標準偏差の平均</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="374"/>
        <source>{} px</source>
        <translation>{} px</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="377"/>
        <source>{}, converged</source>
        <translation>{}、収束</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="377"/>
        <source>{}, NOT converged</source>
        <translation>{}、収束せず</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="383"/>
        <source>{0}, defined by {1} targets</source>
        <translation>{0}、{1} 点のターゲットで定義</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="386"/>
        <source>{} observation(s)</source>
        <translation>{} 観測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="387"/>
        <source>Warnings ({})</source>
        <translation>警告 ({})</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="422"/>
        <source>Rejected observations ({})</source>
        <translation>棄却された観測 ({})</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="422"/>
        <source>Rejected observations: none</source>
        <translation>棄却された観測: なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="451"/>
        <source>fixed</source>
        <translation>固定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="455"/>
        <source>Not significant: |value| &lt; 3 σ</source>
        <translation>有意でない: |値| &lt; 3σ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="465"/>
        <source>High correlations: none</source>
        <translation>高い相関: なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="493"/>
        <source>yes</source>
        <translation>はい</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="493"/>
        <source>no</source>
        <translation>いいえ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="499"/>
        <source>Scale bars: none in this run</source>
        <translation>スケールバー: この実行にはなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="499"/>
        <source>Control points: none in this run</source>
        <translation>基準点: この実行にはなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="515"/>
        <source>No warnings.</source>
        <translation>警告はありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="535"/>
        <source>{0}: RMS {1} px</source>
        <translation>{0}: RMS {1} px</translation>
    </message>
</context>
<context>
    <name>RockPhotoDock</name>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="238"/>
        <source>RockPhoto site</source>
        <translation>RockPhoto 現場</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="258"/>
        <source>New site…</source>
        <translation>新しい現場…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="261"/>
        <source>Open site…</source>
        <translation>現場を開く…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="265"/>
        <source>RockPhoto settings…</source>
        <translation>RockPhoto の設定…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="288"/>
        <source>Epochs</source>
        <translation>計測回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="290"/>
        <source>Add epoch…</source>
        <translation>計測回を追加…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="292"/>
        <source>Edit epoch…</source>
        <translation>計測回を編集…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="304"/>
        <source>Photos</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="305"/>
        <source>Control points</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="306"/>
        <source>Scale bars</source>
        <translation>スケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="314"/>
        <source>Detect targets</source>
        <translation>ターゲット検出</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="315"/>
        <source>Find the targets in the epoch&apos;s photos (clicked and edited targets are kept)</source>
        <translation>計測回の写真からターゲットを検出します（クリック・編集したターゲットは残ります）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="318"/>
        <source>Adjust</source>
        <translation>調整計算</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="319"/>
        <source>Bundle adjustment of the epoch (kept as a new run)</source>
        <translation>計測回のバンドル調整計算（新しい計算結果として保存）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="332"/>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="352"/>
        <source>Add photos…</source>
        <translation>写真を追加…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="354"/>
        <source>Cameras…</source>
        <translation>カメラ…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="362"/>
        <source>Photo</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="362"/>
        <source>Name</source>
        <translation>名前</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="363"/>
        <source>Camera</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="363"/>
        <source>Size (px)</source>
        <translation>サイズ (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="363"/>
        <source>Focal length</source>
        <translation>焦点距離</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="362"/>
        <source>Targets</source>
        <translation>ターゲット数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="362"/>
        <source>Status</source>
        <translation>状態</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="380"/>
        <source>Drop photo files here to add them to the epoch</source>
        <translation>写真ファイルをここにドロップすると計測回に追加されます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="393"/>
        <source>Add row</source>
        <translation>行を追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="395"/>
        <source>Delete rows</source>
        <translation>行を削除</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="421"/>
        <source>Import CSV…</source>
        <translation>CSV を読み込む…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="412"/>
        <source>Target</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="415"/>
        <source>A sigma of 0 holds that coordinate fixed</source>
        <translation>σ = 0 の座標は固定されます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="423"/>
        <source>Import bar library…</source>
        <translation>スケールバー台帳を読み込む…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="425"/>
        <source>Bar</source>
        <translation>スケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="425"/>
        <source>From</source>
        <translation>始点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="425"/>
        <source>To</source>
        <translation>終点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="425"/>
        <source>Length (m)</source>
        <translation>長さ (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="425"/>
        <source>σ (mm)</source>
        <translation>σ (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="450"/>
        <source>No site open: create one or open a site file (.gpkg).</source>
        <translation>現場が開かれていません。新しい現場を作るか、現場ファイル (.gpkg) を開いてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="454"/>
        <source>local (face view)</source>
        <translation>ローカル（正面図）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="460"/>
        <source>New site</source>
        <translation>新しい現場</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="477"/>
        <source>Site GeoPackage (*.gpkg)</source>
        <translation>現場 GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="473"/>
        <source>Site created: {}</source>
        <translation>現場を作成しました：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="477"/>
        <source>Open site</source>
        <translation>現場を開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="488"/>
        <source>Site opened: {}</source>
        <translation>現場を開きました：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="635"/>
        <source>file missing</source>
        <translation>ファイルなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="637"/>
        <source>not measured</source>
        <translation>未計測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="639"/>
        <source>too few targets</source>
        <translation>ターゲット不足</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="641"/>
        <source>measured</source>
        <translation>計測済み</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="650"/>
        <source>Double-click to choose another camera</source>
        <translation>ダブルクリックでカメラを変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="680"/>
        <source>Photos ({})</source>
        <translation>写真 ({})</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="681"/>
        <source>Add photos to the epoch</source>
        <translation>計測回に写真を追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="691"/>
        <source>Adding photos</source>
        <translation>写真の追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="694"/>
        <source>{n} photo(s) added.</source>
        <translation>写真を {n} 枚追加しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="696"/>
        <source>New camera(s) from EXIF: {}. Check them in Cameras….</source>
        <translation>EXIF から新しいカメラ：{}。「カメラ…」で確認してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="699"/>
        <source>Left out:</source>
        <translation>追加されなかったもの：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="773"/>
        <source>row {}, {}: &apos;{}&apos; is not a number</source>
        <translation>{} 行目、{}：「{}」は数値ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="816"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV ファイル (*.csv)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="832"/>
        <source>Import control points</source>
        <translation>基準点を読み込む</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="832"/>
        <source>{n} control point(s) imported.</source>
        <translation>基準点を {n} 点読み込みました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="836"/>
        <source>Import scale bars</source>
        <translation>スケールバーを読み込む</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="836"/>
        <source>{n} scale bar(s) added.</source>
        <translation>スケールバーを {n} 本追加しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="840"/>
        <source>Import a scale-bar library</source>
        <translation>スケールバー台帳を読み込む</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="840"/>
        <source>{n} scale bar(s) added from the library.</source>
        <translation>台帳からスケールバーを {n} 本追加しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="848"/>
        <source>Another job is running; wait for it or cancel it.</source>
        <translation>別の処理が実行中です。終わるまで待つか、キャンセルしてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="861"/>
        <source>{} cancelled: nothing was written.</source>
        <translation>{}をキャンセルしました。何も書き込まれていません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="864"/>
        <source>{} failed: {}</source>
        <translation>{}に失敗しました：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="898"/>
        <source>Detecting targets</source>
        <translation>ターゲット検出</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="902"/>
        <source>{total} target(s) detected in {n} photo(s).</source>
        <translation>写真 {n} 枚でターゲットを {total} 個検出しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="906"/>
        <source>{} clicked or edited target(s) kept.</source>
        <translation>クリック・編集したターゲット {} 個はそのまま残しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="918"/>
        <source>Adjusting</source>
        <translation>調整計算</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="923"/>
        <source>, not converged</source>
        <translation>、収束せず</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="933"/>
        <source>Adjustment kept as run {}.</source>
        <translation>調整計算の結果を計算 {} として保存しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="883"/>
        <source>writing to the site</source>
        <translation>現場ファイルに書き込み中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="278"/>
        <source>Measure and edit the targets of the selected photo</source>
        <translation>選択した写真のターゲットを計測・編集します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="455"/>
        <source>Site: {name}   CRS: {crs}
File: {file}</source>
        <translation>現場：{name}   座標系：{crs}
ファイル：{file}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="277"/>
        <source>Photo view…</source>
        <translation>写真ビュー…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="923"/>
        <source>Run {run}: σ0 = {s0:.2f} ({it} iterations{conv})
σX = {sx}, σY = {sy}, σZ = {sz}</source>
        <translation>計算 {run}：σ0 = {s0:.2f}（反復 {it} 回{conv}）
σX = {sx}、σY = {sy}、σZ = {sz}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="321"/>
        <source>Compare…</source>
        <translation>比較…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="322"/>
        <source>Displacements and management levels of this epoch against an earlier one (latest runs)</source>
        <translation>この計測回と以前の計測回の変位と管理レベル（最新の調整計算どうし）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="945"/>
        <source>Compare</source>
        <translation>比較</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="945"/>
        <source>Reference epoch:</source>
        <translation>基準の計測回：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="951"/>
        <source>Comparing</source>
        <translation>比較中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="954"/>
        <source>Management level {0}: {1} target(s) moved significantly{2}</source>
        <translation>管理レベル {0}：有意に変位したターゲット {1} 点{2}</translation>
    </message>
</context>
<context>
    <name>RockPhotoOptions</name>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="32"/>
        <source>bright (retro-reflective)</source>
        <translation>明るい（再帰反射）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="33"/>
        <source>dark (printed on white)</source>
        <translation>暗い（白地に印刷）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="34"/>
        <source>automatic</source>
        <translation>自動</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="40"/>
        <source>green</source>
        <translation>緑</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="40"/>
        <source>red</source>
        <translation>赤</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="41"/>
        <source>blue</source>
        <translation>青</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="42"/>
        <source>luma (grey mix)</source>
        <translation>輝度（グレー合成）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="48"/>
        <source>ellipse fit</source>
        <translation>楕円当てはめ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/detect_algorithm.py" line="49"/>
        <source>centroid (eq. 4.1.1)</source>
        <translation>重心（式 4.1.1）</translation>
    </message>
</context>
<context>
    <name>RockPhotoPlugin</name>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="57"/>
        <source>RockPhoto</source>
        <translation>RockPhoto</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="67"/>
        <source>Bundle adjustment…</source>
        <translation>バンドル調整…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="69"/>
        <source>Adjust one epoch of target photographs</source>
        <translation>1 計測回分のターゲット写真を調整します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="71"/>
        <source>Network pre-analysis…</source>
        <translation>撮影計画の事前解析…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="73"/>
        <source>Predict the precision of a planned camera network</source>
        <translation>計画した撮影配置の精度を予測します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="55"/>
        <source>Roc&amp;kPhoto</source>
        <translation>RockPhoto(&amp;K)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="60"/>
        <source>Site dock</source>
        <translation>現場ドック</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="63"/>
        <source>Show or hide the RockPhoto site dock (epochs, photos, targets, adjustment)</source>
        <translation>RockPhoto 現場ドック（計測回・写真・ターゲット・調整計算）の表示／非表示</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="75"/>
        <source>Settings…</source>
        <translation>設定…</translation>
    </message>
</context>
<context>
    <name>RockPhotoProvider</name>
    <message>
        <location filename="../rockphoto_plugin/processing/provider.py" line="28"/>
        <source>RockPhoto</source>
        <translation>RockPhoto</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/provider.py" line="31"/>
        <source>RockPhoto close-range photogrammetry</source>
        <translation>RockPhoto 近接写真測量</translation>
    </message>
</context>
<context>
    <name>RockPhotoReport</name>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="14"/>
        <source>σ0 {0:.3f} ({1:.4f} px), RMS {2:.4f} px, {3} iterations</source>
        <translation>σ0 {0:.3f}（{1:.4f} 画素）、残差 RMS {2:.4f} 画素、反復 {3} 回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="19"/>
        <source>(not converged)</source>
        <translation>（収束せず）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="23"/>
        <source>Internal precision σX {0}  σY {1}  σZ {2}  σXYZ {3} {4}</source>
        <translation>内部精度 σX {0}  σY {1}  σZ {2}  σXYZ {3} {4}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="27"/>
        <source>(scale arbitrary: no scale bar or control)</source>
        <translation>（縮尺は任意：スケールバーも基準点もありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="29"/>
        <source>Datum {0}; redundancy {1}; {2} observations</source>
        <translation>データム {0}、冗長度 {1}、観測数 {2}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="32"/>
        <source>{0} well-determined targets define the datum</source>
        <translation>精度の良いターゲット {0} 点でデータムを定義</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="36"/>
        <source>Rejected: photo {0}, target {1} (w = {2:.1f})</source>
        <translation>棄却：写真 {0}、ターゲット {1}（w = {2:.1f}）</translation>
    </message>
</context>
<context>
    <name>ScaleBarDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="120"/>
        <source>New scale bar</source>
        <translation>新しいスケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="132"/>
        <source>Scale bar from {} to {}</source>
        <translation>スケールバー {} – {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="133"/>
        <source>Length:</source>
        <translation>長さ:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="134"/>
        <source>Sigma of the length:</source>
        <translation>長さの標準偏差:</translation>
    </message>
</context>
<context>
    <name>SettingsDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="63"/>
        <source>RockPhoto settings</source>
        <translation>RockPhoto の設定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="71"/>
        <source>Used for observations that carry no sigma of their own</source>
        <translation>個別の σ を持たない観測に使われます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="73"/>
        <source>Ring code, 12 sectors</source>
        <translation>リングコード（12 分割）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="74"/>
        <source>Ring code, 14 sectors</source>
        <translation>リングコード（14 分割）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="75"/>
        <source>MicMac (MMVII) 14-bit code</source>
        <translation>MicMac (MMVII) 14 ビットコード</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="76"/>
        <source>ArUco markers</source>
        <translation>ArUco マーカー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="77"/>
        <source>None (uncoded targets only)</source>
        <translation>なし（コードなしターゲットのみ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="87"/>
        <source>Bright targets on a dark ground (retro-reflective)</source>
        <translation>暗い背景に明るいターゲット（再帰反射）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="89"/>
        <source>Dark targets on a bright ground (printed)</source>
        <translation>明るい背景に暗いターゲット（印刷）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="91"/>
        <source>A-priori image sigma:</source>
        <translation>画像観測の事前 σ：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="92"/>
        <source>Coded targets:</source>
        <translation>コードターゲット：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="93"/>
        <source>Least target diameter:</source>
        <translation>ターゲットの最小直径：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="94"/>
        <source>Targets:</source>
        <translation>ターゲット：</translation>
    </message>
</context>
<context>
    <name>TsCheckAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="457"/>
        <source>Check against total station</source>
        <translation>トータルステーションとの照合</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="460"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="466"/>
        <source>Compares distances between target pairs from photogrammetry with the total station&apos;s (seed Table 5.2.2) and, with three or more common targets, fits a 3D similarity to the total-station frame.</source>
        <translation>写真測量によるターゲット間距離をトータルステーションの距離と比較し（表5.2.2）、共通ターゲットが3点以上あればトータルステーション座標系への3次元相似変換を求めます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="466"/>
        <source>Points: points.csv of an adjust output (points_cov.csv beside it is used). Total-station file: target,X,Y,Z. Pairs: a,b[,distance_m]. Give the total-station file, the pairs, or both.</source>
        <translation>点：バンドル調整出力の points.csv（同じフォルダの points_cov.csv も使います）。トータルステーションファイル：target,X,Y,Z。ペア：a,b[,distance_m]。トータルステーションファイル、ペア、またはその両方を指定してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="466"/>
        <source>Writes distances.csv, tscheck.json and, with a similarity, residuals.csv into the output folder.</source>
        <translation>出力フォルダに distances.csv、tscheck.json と、相似変換を求めた場合は residuals.csv を書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="478"/>
        <source>Adjusted points (points.csv)</source>
        <translation>調整済みの点 (points.csv)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="480"/>
        <source>Total-station coordinates (CSV)</source>
        <translation>トータルステーション座標 (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="483"/>
        <source>Target pairs (CSV)</source>
        <translation>ターゲットのペア (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="485"/>
        <source>Total-station sigma, constant part (mm)</source>
        <translation>トータルステーションの標準偏差・固定分 (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="488"/>
        <source>Total-station sigma, distance part (ppm)</source>
        <translation>トータルステーションの標準偏差・距離比例分 (ppm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="491"/>
        <source>Outlier factor</source>
        <translation>異常値の判定係数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="494"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="497"/>
        <source>Pairs compared</source>
        <translation>比較したペア数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="498"/>
        <source>Distance RMS (mm)</source>
        <translation>距離の RMS (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="499"/>
        <source>Outliers</source>
        <translation>異常値の数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="500"/>
        <source>Similarity RMS (mm)</source>
        <translation>相似変換の RMS (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="512"/>
        <source>Give the total-station coordinates, the target pairs with measured distances, or both</source>
        <translation>トータルステーション座標、実測距離付きのターゲットペア、またはその両方を指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="517"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="523"/>
        <source>Comparing with the total station</source>
        <translation>トータルステーションと比較中</translation>
    </message>
</context>
</TS>
