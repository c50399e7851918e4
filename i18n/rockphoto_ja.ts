<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP" sourcelanguage="en">
<context>
    <name>AdjustAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="74"/>
        <source>Bundle adjustment</source>
        <translation>バンドル調整</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="77"/>
        <source>Photogrammetry</source>
        <translation>写真測量</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="104"/>
        <source>Cameras file (CSV)</source>
        <translation>カメラファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="106"/>
        <source>Images file (CSV)</source>
        <translation>画像ファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="108"/>
        <source>Image observations file (CSV)</source>
        <translation>画像観測ファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="110"/>
        <source>Scale bars file (CSV)</source>
        <translation>スケールバーファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="113"/>
        <source>Control points file (CSV)</source>
        <translation>基準点ファイル (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="116"/>
        <source>Datum</source>
        <translation>データム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="130"/>
        <source>A-priori image sigma (px)</source>
        <translation>画像座標の事前標準偏差 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="135"/>
        <source>Open the adjusted points as a layer</source>
        <translation>調整済みの点をレイヤとして開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="138"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="141"/>
        <source>Sigma naught</source>
        <translation>単位重みの標準偏差 σ0</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="142"/>
        <source>Sigma naught (px)</source>
        <translation>単位重みの標準偏差 σ0 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="144"/>
        <source>RMS of residuals (px)</source>
        <translation>残差の RMS (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="145"/>
        <source>Mean point sigma XYZ (m)</source>
        <translation>点の平均標準偏差 XYZ (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="168"/>
        <source>Invalid datum index: {}</source>
        <translation>無効なデータム番号です: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="178"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="184"/>
        <source>Datum: {}; free interior parameters: {}</source>
        <translation>データム: {}、推定する内部標定要素: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="222"/>
        <source>RockPhoto points</source>
        <translation>RockPhoto 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="219"/>
        <source>Could not open {} as a layer</source>
        <translation>{} をレイヤとして開けませんでした</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="83"/>
        <source>Adjusts one epoch of target photographs by a self-calibrating bundle adjustment and writes points.csv, points_cov.csv, cameras.csv, images.csv, residuals.csv and summary.json into the output folder.</source>
        <translation>1 計測回分のターゲット写真をセルフキャリブレーション付きバンドル調整で解き、points.csv、points_cov.csv、cameras.csv、images.csv、residuals.csv、summary.json を出力フォルダに書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="83"/>
        <source>Input files are UTF-8 CSV with one header row: cameras (camera,width_px,height_px,pixel_size_mm,c_mm,...), images (image,camera,...), observations (image,target,col_px,row_px[,sigma_px]), optional scale bars (from,to,length_m,sigma_m) and control points (target,X,Y,Z,sX,sY,sZ).</source>
        <translation>入力ファイルはヘッダ行 1 行付きの UTF-8 CSV です: カメラ (camera,width_px,height_px,pixel_size_mm,c_mm,...)、画像 (image,camera,...)、観測 (image,target,col_px,row_px[,sigma_px])、任意でスケールバー (from,to,length_m,sigma_m) と基準点 (target,X,Y,Z,sX,sY,sZ)。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="116"/>
        <source>auto (control if a control file is given)</source>
        <translation>自動（基準点ファイルがあれば基準点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="116"/>
        <source>inner constraints on the targets (G3)</source>
        <translation>ターゲットへの内部拘束（G3）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="116"/>
        <source>inner constraints on the photos and targets (G1G3)</source>
        <translation>写真とターゲットへの内部拘束（G1G3）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="116"/>
        <source>control points</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="83"/>
        <source>Lens model: default (Brown's c,xp,yp,k1,k2,k3,p1,p2, and the affinity b1,b2 when the data show it significant), extended (also polynomial corrections of degree 3–6, each group kept when significant), brown, a comma-separated list of free parameters such as c,xp,yp,k1,k2, or none for a calibrated camera.</source>
        <translation>レンズモデル：default（Brown の c,xp,yp,k1,k2,k3,p1,p2 と、データが有意と示すときのアフィン b1,b2）、extended（3～6 次の多項式補正も推定し、各グループは有意なときだけ残す）、brown、c,xp,yp,k1,k2 のような推定する要素のカンマ区切りの一覧、または校正済みカメラなら none。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="83"/>
        <source>Split check: adjust two independent photo sets (by camera, series or station) alone and compare them, a check of the stated precision that needs no reference.</source>
        <translation>分割検査：独立な二つの写真の組（カメラ、撮影シリーズ、撮影点ごと）を別々に調整して比較します。基準座標の要らない、示された精度の検査です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="123"/>
        <source>Lens model or free interior parameters</source>
        <translation>レンズモデルまたは推定する内部標定要素</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="126"/>
        <source>Split check of the stated precision</source>
        <translation>示された精度の分割検査</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="126"/>
        <source>none</source>
        <translation>なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="126"/>
        <source>by camera</source>
        <translation>カメラごと</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="126"/>
        <source>by photo series (folder)</source>
        <translation>撮影シリーズ（フォルダ）ごと</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/adjust_algorithm.py" line="126"/>
        <source>by station</source>
        <translation>撮影点ごと</translation>
    </message>
</context>
<context>
    <name>CameraChoiceDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/camera_choice.py" line="17"/>
        <source>Camera of the photos</source>
        <translation>写真のカメラ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/camera_choice.py" line="22"/>
        <source>… and {n} more</source>
        <translation>… ほか {n} 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/camera_choice.py" line="24"/>
        <source>{n} photo(s) have no camera in their EXIF (no focal length or pixel size): {names}.
Choose the camera they were taken with, or create it.</source>
        <translation>{n} 枚の写真の EXIF にカメラの情報（焦点距離・画素サイズ）がありません：{names}。
撮影したカメラを選ぶか、新しく作成してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/camera_choice.py" line="33"/>
        <source>New camera…</source>
        <translation>新しいカメラ…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/camera_choice.py" line="36"/>
        <source>Camera:</source>
        <translation>カメラ：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/camera_choice.py" line="41"/>
        <source>Add the photos</source>
        <translation>写真を追加</translation>
    </message>
</context>
<context>
    <name>CameraDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="112"/>
        <source>Cameras of the site</source>
        <translation>現場のカメラ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="116"/>
        <source>Name</source>
        <translation>名前</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="116"/>
        <source>Width (px)</source>
        <translation>幅 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="116"/>
        <source>Height (px)</source>
        <translation>高さ (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="117"/>
        <source>Pixel size (mm)</source>
        <translation>画素寸法 (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="117"/>
        <source>c (mm)</source>
        <translation>c (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="117"/>
        <source>xp (mm)</source>
        <translation>xp (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="118"/>
        <source>yp (mm)</source>
        <translation>yp (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="127"/>
        <source>Add camera</source>
        <translation>カメラを追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="129"/>
        <source>Remove camera</source>
        <translation>カメラを削除</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="170"/>
        <source>row {}: a name and positive width, height, pixel size and c are needed</source>
        <translation>{} 行目：名前と、正の幅・高さ・画素寸法・c が必要です</translation>
    </message>
</context>
<context>
    <name>CheckedAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/checked_algorithm.py" line="27"/>
        <source>unknown parameter(s) {names} (this algorithm has: {known})</source>
        <translation>不明なパラメーター {names}（このアルゴリズムのパラメーター: {known}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/checked_algorithm.py" line="41"/>
        <source>{name}: &apos;{value}&apos; is not a finite number</source>
        <translation>{name}: '{value}' は有限の数値ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/checked_algorithm.py" line="46"/>
        <source>{name}: &apos;{value}&apos; is not a coordinate reference system QGIS knows</source>
        <translation>{name}: '{value}' は QGIS が知っている座標参照系ではありません</translation>
    </message>
</context>
<context>
    <name>CompareAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="146"/>
        <source>Compare epochs (displacements and alert levels)</source>
        <translation>計測回比較（変位と管理レベル）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="149"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="155"/>
        <source>Aligns later epochs on the stable points of the reference epoch, tests each target&apos;s displacement, computes strain and the management level (I-IV) of the latest epoch.</source>
        <translation>後続計測回を基準計測回の不動点に合わせ、各ターゲットの変位を検定し、ひずみと最新計測回の管理レベル（I〜IV）を求めます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="155"/>
        <source>Each epoch is an adjust output folder (points.csv, points_cov.csv, summary.json). Give the later epochs in time order, one folder per line or separated by &apos;;&apos;.</source>
        <translation>各計測回はバンドル調整の出力フォルダ（points.csv、points_cov.csv、summary.json）です。後続計測回を時刻順に、1行に1フォルダまたは「;」区切りで指定してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="155"/>
        <source>Stable points: auto (all common points, unstable ones removed) or a comma-separated list such as T01,T02,T05. Without a rule file the default rules (seed Table 5.1.2) are used.</source>
        <translation>不動点：auto（共通点すべてから不安定な点を除外）または T01,T02,T05 のようなカンマ区切りの一覧。ルールファイルを指定しない場合は既定のルール（表5.1.2）を使います。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="155"/>
        <source>Multiple testing: with Holm (default) or Bonferroni the chance that any stable target of an epoch is flagged stays at the significance level; with None each target is tested at that level, so with many targets some stable target is flagged in most epochs. The minimal detectable displacement is reported at the family-wise level too.</source>
        <translation>多重検定：Holm（既定）または Bonferroni では、ある計測回で不動のターゲットのどれかが誤って有意と判定される確率が有意水準以下に保たれます。「なし」では各ターゲットをその水準で個別に検定するため、ターゲットが多いとほとんどの計測回でいずれかの不動ターゲットが有意と判定されます。最小検出変位はファミリー全体の水準でも出力されます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="155"/>
        <source>Writes displacements.csv, alignment.json, strain.csv, alerts.json and, for dated epochs, velocity.csv. The optional point layer holds the displacements at the reference position (X, Y of the face view).</source>
        <translation>displacements.csv、alignment.json、strain.csv、alerts.json と、日時付きの計測回では velocity.csv を書き出します。任意のポイントレイヤには基準位置（正面図の X, Y）での変位が入ります。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="176"/>
        <source>Reference epoch folder</source>
        <translation>基準計測回フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="179"/>
        <source>Later epoch folders (one per line or separated by &apos;;&apos;)</source>
        <translation>後続計測回フォルダ（1行に1つ、または「;」区切り）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="182"/>
        <source>Stable points (auto or T01,T02,...)</source>
        <translation>不動点（auto または T01,T02,...）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="185"/>
        <source>Rule file (JSON)</source>
        <translation>ルールファイル (JSON)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="187"/>
        <source>Significance level</source>
        <translation>有意水準</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="191"/>
        <source>Multiple-testing control over the targets</source>
        <translation>ターゲット間の多重検定の制御</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="191"/>
        <source>Holm (family-wise)</source>
        <translation>Holm（ファミリーワイズ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="191"/>
        <source>Bonferroni (family-wise)</source>
        <translation>Bonferroni（ファミリーワイズ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="191"/>
        <source>None (each target at the significance level)</source>
        <translation>なし（各ターゲットを有意水準で個別に検定）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="196"/>
        <source>Power for the minimal detectable displacement</source>
        <translation>最小検出変位の検出力</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="200"/>
        <source>Test</source>
        <translation>検定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="202"/>
        <source>Transformation between epochs</source>
        <translation>計測回間の座標変換</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="206"/>
        <source>True azimuth of -Z (into the face), degrees</source>
        <translation>-Z（斜面の奥向き）の真方位（度）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="210"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="212"/>
        <source>Displacements (face view X, Y)</source>
        <translation>変位（正面図 X, Y）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="216"/>
        <source>Overall level</source>
        <translation>全体の管理レベル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="217"/>
        <source>Overall state</source>
        <translation>全体の状態</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="218"/>
        <source>Latest epoch</source>
        <translation>最新計測回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="219"/>
        <source>Targets with a significant displacement (latest epoch)</source>
        <translation>有意な変位のあるターゲット数（最新計測回）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="233"/>
        <source>Give at least one later epoch folder</source>
        <translation>後続計測回フォルダを1つ以上指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="244"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="253"/>
        <source>Reading epoch {}</source>
        <translation>計測回 {} を読み込み中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="257"/>
        <source>Aligning epochs and testing displacements</source>
        <translation>計測回の位置合わせと変位の検定中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="262"/>
        <source>Writing results</source>
        <translation>結果を書き出し中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="272"/>
        <source>{} epoch(s); latest {}: {} significant target(s); overall level {} ({})</source>
        <translation>計測回 {} 回；最新 {}：有意なターゲット {} 点；全体の管理レベル {}（{}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="290"/>
        <source>Writing the displacement layer</source>
        <translation>変位レイヤを書き出し中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="202"/>
        <source>automatic</source>
        <translation>自動</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="202"/>
        <source>rigid</source>
        <translation>剛体変換</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="202"/>
        <source>similarity</source>
        <translation>相似変換</translation>
    </message>
</context>
<context>
    <name>CompareDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="70"/>
        <source>Compare epochs</source>
        <translation>計測回の比較</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="79"/>
        <source>Epochs</source>
        <translation>計測回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="84"/>
        <source>The epoch every other one is compared with (usually the first survey)</source>
        <translation>他のすべての計測回を比較する基準の計測回（通常は初回計測）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="86"/>
        <source>Reference epoch:</source>
        <translation>基準計測回:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="89"/>
        <source>Compared epochs:</source>
        <translation>比較する計測回:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="92"/>
        <source>Stable points (datum of the comparison)</source>
        <translation>不動点（比較の座標基準）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="94"/>
        <source>Found automatically (targets that did not move significantly)</source>
        <translation>自動で選ぶ（有意に動いていないターゲット）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="96"/>
        <source>Chosen:</source>
        <translation>指定:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="115"/>
        <source>Tests and management levels</source>
        <translation>検定と管理レベル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="122"/>
        <source>Significance level α:</source>
        <translation>有意水準 α:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="124"/>
        <source>Holm (recommended)</source>
        <translation>Holm（推奨）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="124"/>
        <source>Bonferroni</source>
        <translation>Bonferroni</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="125"/>
        <source>None (each target alone)</source>
        <translation>なし（ターゲットごとに検定）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="128"/>
        <source>Family-wise control:</source>
        <translation>多重検定の補正:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="130"/>
        <source>Rules (*.json)</source>
        <translation>規則 (*.json)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="131"/>
        <source>Empty: the seed&apos;s Tables 5.1.1 and 5.1.2</source>
        <translation>空欄: 表5.1.1・表5.1.2の規則</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="132"/>
        <source>Level rules (JSON):</source>
        <translation>管理レベルの規則 (JSON):</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="135"/>
        <source>Map (georeferencing)</source>
        <translation>地図（座標変換）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="138"/>
        <source>Face view only (no georeferencing)</source>
        <translation>法面座標のみ（座標変換なし）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="140"/>
        <source>JGD2011 / Japan Plane Rectangular CS {}</source>
        <translation>JGD2011 / 平面直角座標系 第{}系</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="147"/>
        <source>Map CRS:</source>
        <translation>地図の座標系:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="154"/>
        <source>Total-station file:</source>
        <translation>トータルステーションのファイル:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="158"/>
        <source>From the column names (X,Y = north,east in the Japan Plane CSs)</source>
        <translation>列名から判断（平面直角座標系では X,Y = 北,東）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="160"/>
        <source>X = east, Y = north</source>
        <translation>X = 東、Y = 北</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="161"/>
        <source>X = north, Y = east</source>
        <translation>X = 北、Y = 東</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="162"/>
        <source>Columns X, Y:</source>
        <translation>X・Y 列:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="164"/>
        <source>Similarity (7 parameters, scale from the total station)</source>
        <translation>相似変換（7パラメータ、縮尺はトータルステーションから）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="166"/>
        <source>Rigid (6 parameters, scale from the scale bars)</source>
        <translation>剛体変換（6パラメータ、縮尺はスケールバーから）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="168"/>
        <source>Transformation:</source>
        <translation>変換:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="185"/>
        <source>Displacement arrows are drawn this many times their length</source>
        <translation>変位の矢印をこの倍率で描きます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="187"/>
        <source>Arrow exaggeration:</source>
        <translation>矢印の拡大率:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="190"/>
        <source>Heights stay as the total station gives them (no geoid model is applied).</source>
        <translation>高さはトータルステーションの値のままです（ジオイドモデルは適用しません）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="208"/>
        <source>Compare</source>
        <translation>比較</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="297"/>
        <source>Choose at least one epoch to compare with the reference.</source>
        <translation>基準と比較する計測回を1つ以上選んでください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="299"/>
        <source>Choose at least three stable targets (or let them be found automatically).</source>
        <translation>不動点のターゲットを3つ以上選んでください（または自動で選びます）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="303"/>
        <source>Choose the map CRS of the total-station file.</source>
        <translation>トータルステーションのファイルの座標系を選んでください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="209"/>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="170"/>
        <source>Check points (optional):</source>
        <translation>検査点（任意）:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="188"/>
        <source>Error ellipses (95 %) as a layer</source>
        <translation>誤差楕円（95 %）をレイヤにする</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="149"/>
        <source>Total-station points:</source>
        <translation>トータルステーション点:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="172"/>
        <source>Total-station points (*.csv *.txt *.sim *.SIM)</source>
        <translation>トータルステーション点 (*.csv *.txt *.sim *.SIM)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="152"/>
        <source>Targets measured by total station in the map CRS (at least three): CSV or SIMA</source>
        <translation>地図の座標系でトータルステーションにより測ったターゲット（3点以上）：CSV または SIMA</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="177"/>
        <source>Name field:</source>
        <translation>点名のフィールド:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="178"/>
        <source>Height:</source>
        <translation>高さ:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="173"/>
        <source>Targets measured by total station to check the photogrammetry against (not used for the transformation): CSV or SIMA</source>
        <translation>写真測量の結果を照合するためにトータルステーションで測ったターゲット（座標変換には使いません）：CSV または SIMA</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="176"/>
        <source>Check point file:</source>
        <translation>検査点のファイル:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="231"/>
        <source>A point layer of the project with the total-station points, or none to read a file</source>
        <translation>トータルステーション点を持つプロジェクトのポイントレイヤ（なしにするとファイルから読みます）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="234"/>
        <source>The field that holds the target names</source>
        <translation>ターゲット名を持つフィールド</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/compare_dialog.py" line="238"/>
        <source>The field that holds the heights; empty: the Z of the geometry</source>
        <translation>高さを持つフィールド（空欄：ジオメトリの Z）</translation>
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
        <location filename="../rockphoto_plugin/core/adjustment.py" line="780"/>
        <source>the scale rests on one scale bar, {bar}: nothing checks its length (a second bar would)</source>
        <translation>縮尺はスケールバー {bar} の1本だけで決まっています：その長さを検査するものがありません（2本目があれば検査できます）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="206"/>
        <source>value missing</source>
        <translation>値がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/textfile.py" line="73"/>
        <source>file not found</source>
        <translation>ファイルが見つかりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="131"/>
        <source>photo not found</source>
        <translation>写真が見つかりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="76"/>
        <source>the file is empty (no header row)</source>
        <translation>ファイルが空です（見出し行がありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="106"/>
        <source>truncated or corrupt JPEG (the data end before the end-of-image marker)</source>
        <translation>JPEG が途中で切れているか壊れています（画像終了マーカーの前でデータが終わっています）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="150"/>
        <source>cannot read the photo (not a JPEG/TIFF/PNG image, or corrupt)</source>
        <translation>写真を読み込めません（JPEG/TIFF/PNG 画像でないか、壊れています）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="238"/>
        <source>the control datum needs control points (--control)</source>
        <translation>control データムには基準点が必要です（--control）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="242"/>
        <source>control points only place the free network; they do not constrain it with datum &apos;{datum}&apos;</source>
        <translation>データム '{datum}' では基準点は自由網の位置決めにのみ使われ、拘束しません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/approximations.py" line="276"/>
        <source>no two photos share 8 or more targets: the network cannot be oriented from scratch</source>
        <translation>共通のターゲットを8点以上持つ写真の組がありません：ネットワークを初めから標定できません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/approximations.py" line="294"/>
        <source>relative orientation failed for every photo pair</source>
        <translation>どの写真の組でも相互標定に失敗しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/dlt.py" line="47"/>
        <source>the known points are coplanar or collinear: use the planar DLT</source>
        <translation>既知点が同一平面上または一直線上にあります：平面 DLT を使ってください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/dlt.py" line="132"/>
        <source>planar resection failed: the points are behind the camera</source>
        <translation>平面の後方交会に失敗しました：点がカメラの後ろにあります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/jobs.py" line="22"/>
        <source>must be a positive number</source>
        <translation>正の数値が必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/outputs.py" line="32"/>
        <source>is a file, not a folder</source>
        <translation>フォルダーではなくファイルです</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/textfile.py" line="76"/>
        <source>is a folder, not a file</source>
        <translation>ファイルではなくフォルダーです</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/outputs.py" line="86"/>
        <source>the result would overwrite this input file: give another output</source>
        <translation>結果がこの入力ファイルを上書きしてしまいます：別の出力先を指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="110"/>
        <source>truncated PNG (no IEND chunk)</source>
        <translation>PNG が途中で切れています（IEND チャンクがありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="96"/>
        <source>no target was detected in any photo</source>
        <translation>どの写真でもターゲットが検出されませんでした</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="210"/>
        <source>no bar listed</source>
        <translation>スケールバーが1本も記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="250"/>
        <source>bundle adjustment of the matched observations failed: {msg}</source>
        <translation>対応付けた観測のバンドル調整に失敗しました：{msg}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="52"/>
        <source>the design must be a JSON object</source>
        <translation>計画は JSON オブジェクトである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="57"/>
        <source>missing key</source>
        <translation>キーがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="104"/>
        <source>must be an object {{...}}</source>
        <translation>オブジェクト {{...}} である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="109"/>
        <source>must be a non-empty list [...]</source>
        <translation>空でないリスト [...] である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="144"/>
        <source>must be a file name</source>
        <translation>ファイル名である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="231"/>
        <source>must be a list [...]</source>
        <translation>リスト [...] である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="284"/>
        <source>must be a text such as &quot;c,xp,yp,k1,k2&quot;</source>
        <translation>&quot;c,xp,yp,k1,k2&quot; のようなテキストである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="296"/>
        <source>pre-analysis supports the inner datums only</source>
        <translation>事前解析は内部データム（inner）のみに対応しています</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="235"/>
        <source>no camera listed</source>
        <translation>カメラが1台も記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/photo_targets.py" line="43"/>
        <source>no image listed</source>
        <translation>写真が1枚も記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="405"/>
        <source>no observation listed</source>
        <translation>観測が1つも記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="857"/>
        <source>a scale bar needs two different targets</source>
        <translation>スケールバーには異なる2点のターゲットが必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="444"/>
        <source>no scale bar listed</source>
        <translation>スケールバーが1本も記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="469"/>
        <source>a sigma cannot be negative</source>
        <translation>標準偏差は負にできません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="485"/>
        <source>no control point listed</source>
        <translation>基準点が1点も記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="488"/>
        <source>none of the control points is in a photo</source>
        <translation>どの基準点も写真に写っていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="92"/>
        <source>cancelled by the user</source>
        <translation>ユーザーが中止しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/alignment.py" line="171"/>
        <source>transform must be auto, rigid or similarity</source>
        <translation>transform は auto、rigid、similarity のいずれかである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/alignment.py" line="285"/>
        <source>congruency test failed on the named reference points: at least one of them moved (use --stable auto to identify it)</source>
        <translation>指定した参照点の合同性検定が不合格です：少なくとも1点が動いています（特定するには --stable auto を使ってください）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/analysis.py" line="88"/>
        <source>give at least one --epoch to compare with the reference</source>
        <translation>基準計測回と比較する --epoch を1つ以上指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/analysis.py" line="217"/>
        <source>epoch dates missing: time-window rules and velocities not evaluated</source>
        <translation>計測回の日付がありません：期間の規則と速度は評価していません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="163"/>
        <source>file missing</source>
        <translation>ファイルがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="120"/>
        <source>no targets</source>
        <translation>ターゲットがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="135"/>
        <source>not a folder (expected an adjust output folder)</source>
        <translation>フォルダーではありません（調整計算の出力フォルダーが必要です）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="143"/>
        <source>covariance file points_cov.csv missing: the deformation tests need each target&apos;s 3x3 covariance</source>
        <translation>共分散ファイル points_cov.csv がありません：変状の検定には各ターゲットの 3x3 共分散が必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="576"/>
        <source>invalid JSON: {msg}</source>
        <translation>JSON が正しくありません：{msg}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="178"/>
        <source>not the summary of an adjust output (a JSON object)</source>
        <translation>調整計算の出力の概要（JSON オブジェクト）ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="191"/>
        <source>redundancy must be a non-negative integer</source>
        <translation>冗長度は0以上の整数である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="69"/>
        <source>time and displacement must be equal-length lists</source>
        <translation>時刻と変位は同じ長さのリストである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="74"/>
        <source>times must increase strictly (row {row})</source>
        <translation>時刻は狭義単調増加である必要があります（{row} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="80"/>
        <source>smooth must be &gt;= 1</source>
        <translation>smooth は1以上である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="107"/>
        <source>rule file must be an object with a &apos;rules&apos; list</source>
        <translation>規則ファイルは 'rules' リストを持つオブジェクトである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="113"/>
        <source>&apos;levels&apos; must be a list of objects</source>
        <translation>'levels' はオブジェクトのリストである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="118"/>
        <source>&apos;levels&apos; must list I, II, III, IV in order</source>
        <translation>'levels' は I、II、III、IV を順に並べる必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="127"/>
        <source>a rule must be an object {{...}}</source>
        <translation>規則はオブジェクト {{...}} である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="131"/>
        <source>level must be one of I, II, III, IV</source>
        <translation>level は I、II、III、IV のいずれかである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="137"/>
        <source>&apos;all&apos; must be a non-empty list of conditions</source>
        <translation>'all' は空でない条件のリストである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="145"/>
        <source>a condition must be an object {{...}}</source>
        <translation>条件はオブジェクト {{...}} である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="151"/>
        <source>quantity must be displacement, velocity or inverse_velocity</source>
        <translation>quantity は displacement（変位）、velocity（速度）、inverse_velocity（逆速度）のいずれかである必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="165"/>
        <source>window_days must be a positive number</source>
        <translation>window_days は正の数値である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="186"/>
        <source>persist_epochs must be a whole number &gt;= 1</source>
        <translation>persist_epochs は1以上の整数である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="197"/>
        <source>rule file missing</source>
        <translation>規則ファイルがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tscheck.py" line="40"/>
        <source>fewer than 2 targets common to the photogrammetric points and the total-station coordinates</source>
        <translation>写真測量の点とトータルステーションの座標に共通するターゲットが2点未満です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/aruco.py" line="27"/>
        <source>this OpenCV has no aruco module (install opencv contrib)</source>
        <translation>この OpenCV には aruco モジュールがありません（opencv contrib をインストールしてください）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/detection.py" line="104"/>
        <source>an image must be 2-D (grey) or 3-D (colour), got shape {shape}</source>
        <translation>画像は2次元（グレー）か3次元（カラー）である必要があります（形状 {shape}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/matching.py" line="85"/>
        <source>only {n} coded target(s) found in the photos: at least 6 (8 shared by two photos) are needed to orient them</source>
        <translation>写真で見つかったコードターゲットは {n} 点だけです：標定には6点以上（2枚の写真に共通するもの8点）が必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/scalebars.py" line="14"/>
        <source>a bar needs two different targets</source>
        <translation>スケールバーには異なる2点のターゲットが必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/sheet_identification.py" line="223"/>
        <source>no combination of the control candidates fits the sheet</source>
        <translation>識別マーク候補のどの組み合わせもシートに合いません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="70"/>
        <source>epoch &apos;{epoch}&apos; has no adjustment run yet: adjust it first</source>
        <translation>計測回 '{epoch}' はまだ調整計算されていません：先に調整計算してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/compare_job.py" line="80"/>
        <source>choose at least one epoch to compare with the reference</source>
        <translation>基準計測回と比較する計測回を1つ以上選んでください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="40"/>
        <source>unknown polarity &apos;{polarity}&apos; (bright, dark, auto)</source>
        <translation>不明な極性 '{polarity}' です（bright、dark、auto）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="52"/>
        <source>unknown centre &apos;{centre}&apos; (ellipse, centroid)</source>
        <translation>不明な中心の求め方 '{centre}' です（ellipse、centroid）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="124"/>
        <source>none of the {n} photos could be read</source>
        <translation>{n} 枚の写真のどれも読み込めませんでした</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="85"/>
        <source>mixed time formats (ISO and days)</source>
        <translation>時刻の形式が混在しています（ISO と日数）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="90"/>
        <source>times out of order or repeated</source>
        <translation>時刻の順序が正しくないか、重複しています</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="97"/>
        <source>no data rows</source>
        <translation>データ行がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/photo_edits.py" line="177"/>
        <source>photo &apos;{photo}&apos; has no observation of &apos;{target}&apos;</source>
        <translation>写真 '{photo}' には '{target}' の観測がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/photo_edits.py" line="195"/>
        <source>photo &apos;{photo}&apos; has &apos;{target}&apos; already</source>
        <translation>写真 '{photo}' にはすでに '{target}' があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/photo_edits.py" line="245"/>
        <source>a target id cannot be empty</source>
        <translation>ターゲットの ID は空にできません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/photo_edits.py" line="249"/>
        <source>the new id is the old one</source>
        <translation>新しい ID が元の ID と同じです</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/run_report.py" line="275"/>
        <source>epoch &apos;{epoch}&apos; has no adjustment run yet</source>
        <translation>計測回 '{epoch}' はまだ調整計算されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="469"/>
        <source>the file exists already; open it or choose another name</source>
        <translation>ファイルはすでにあります。それを開くか、別の名前を選んでください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="475"/>
        <source>the folder does not exist</source>
        <translation>フォルダーがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="497"/>
        <source>cannot create the site file: {msg}</source>
        <translation>現場ファイルを作成できません：{msg}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="510"/>
        <source>no such site file</source>
        <translation>その現場ファイルはありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="526"/>
        <source>not a GeoPackage ({msg})</source>
        <translation>GeoPackage ではありません（{msg}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="532"/>
        <source>not a GeoPackage</source>
        <translation>GeoPackage ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="536"/>
        <source>a GeoPackage, but not a rockphoto site (no rockphoto_site table)</source>
        <translation>GeoPackage ですが rockphoto の現場ではありません（rockphoto_site テーブルがありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="174"/>
        <source>camera &apos;{camera}&apos; is not in this site</source>
        <translation>カメラ '{camera}' はこの現場にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="751"/>
        <source>no photo &apos;{photo}&apos; in epoch &apos;{epoch}&apos;</source>
        <translation>計測回 '{epoch}' に写真 '{photo}' はありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="789"/>
        <source>pixel coordinates must be finite numbers</source>
        <translation>画素座標は有限の数値である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="794"/>
        <source>sigma_px must be positive</source>
        <translation>sigma_px は正の値が必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="852"/>
        <source>a scale bar needs a positive length and sigma</source>
        <translation>スケールバーには正の長さと標準偏差が必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="877"/>
        <source>control point &apos;{target}&apos;: coordinates must be finite and sigmas &gt;= 0</source>
        <translation>基準点 '{target}'：座標は有限、標準偏差は0以上である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="901"/>
        <source>epoch &apos;{epoch}&apos; has no photo</source>
        <translation>計測回 '{epoch}' には写真がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="913"/>
        <source>epoch &apos;{epoch}&apos; has no observation</source>
        <translation>計測回 '{epoch}' には観測がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="940"/>
        <source>control point &apos;{target}&apos; is in no photo of epoch &apos;{epoch}&apos;; it was left out</source>
        <translation>基準点 '{target}' は計測回 '{epoch}' のどの写真にも写っていないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="332"/>
        <source>uncoded targets not matched across the photos ({msg}); they keep their provisional ids</source>
        <translation>コードなしターゲットを写真間で対応付けられませんでした（{msg}）。仮の ID のままです</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="363"/>
        <source>polarity must be bright or dark</source>
        <translation>極性は bright か dark である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="374"/>
        <source>no photo {photo} in epoch &apos;{epoch}&apos;</source>
        <translation>計測回 '{epoch}' に写真 {photo} はありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="140"/>
        <source>no target listed</source>
        <translation>ターゲットが1点も記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="70"/>
        <source>a pair needs two different targets</source>
        <translation>ペアには異なる2点のターゲットが必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="78"/>
        <source>no distance, and no total-station coordinates (--ts) of both targets</source>
        <translation>距離も、両ターゲットのトータルステーション座標（--ts）もありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="84"/>
        <source>no pair listed</source>
        <translation>ペアが1つも記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="92"/>
        <source>give --ts coordinates and/or --pairs with measured distances</source>
        <translation>--ts の座標と、測定距離付きの --pairs の一方または両方を指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="834"/>
        <source> and {n} more</source>
        <translation> ほか {n} 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="39"/>
        <source>; the columns must be separated by commas</source>
        <translation>。列はカンマで区切ってください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="202"/>
        <source>the wrong point cannot be identified with {n} control points</source>
        <translation>基準点が {n} 点では誤った点を特定できません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="202"/>
        <source>{names} fit equally badly</source>
        <translation>{names} はどれも同じくらい合いません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="250"/>
        <source>their spread is small against the network&apos;s</source>
        <translation>基準点の広がりがネットワークに比べて小さい</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/coded_check.py" line="223"/>
        <source>its rays meet that target&apos;s in one point</source>
        <translation>その光線がそのターゲットの光線と1点で交わります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/coded_check.py" line="238"/>
        <source>left to the uncoded targets</source>
        <translation>コードなしターゲットとして残しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/solver.py" line="385"/>
        <source>unknown</source>
        <translation>不明</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="320"/>
        <source>approximate values</source>
        <translation>近似値</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="469"/>
        <source>precision</source>
        <translation>精度</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="286"/>
        <source>done</source>
        <translation>完了</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/compare_job.py" line="98"/>
        <source>comparing</source>
        <translation>比較中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="143"/>
        <source>forecast history</source>
        <translation>予測の履歴</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="226"/>
        <source>matching</source>
        <translation>対応付け</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="416"/>
        <source>writing</source>
        <translation>書き込み中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/faceframe.py" line="68"/>
        <source>the targets lie on one line: no face plane</source>
        <translation>ターゲットが一直線上にあります：法面の平面が決まりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="190"/>
        <source>the georeferencing targets {targets} lie (nearly) on one line: the rotation about it is not determined; give a target off that line</source>
        <translation>座標変換のターゲット {targets} が（ほぼ）一直線上にあります：その直線まわりの回転が決まりません。直線から離れたターゲットを追加してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="126"/>
        <source>not a folder (expected a compare output folder)</source>
        <translation>フォルダーではありません（計測回比較の出力フォルダーが必要です）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="135"/>
        <source>file missing (not a compare output folder?)</source>
        <translation>ファイルがありません（計測回比較の出力フォルダーではない？）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="543"/>
        <source>give at least one epoch folder</source>
        <translation>計測回のフォルダーを1つ以上指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="451"/>
        <source>give the CRS of the total-station coordinates (e.g. EPSG:6677)</source>
        <translation>トータルステーション座標の座標系を指定してください（例：EPSG:6677）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="369"/>
        <source>choose at least one epoch</source>
        <translation>計測回を1つ以上選んでください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="378"/>
        <source>the site has no CRS: choose one (e.g. EPSG:6677)</source>
        <translation>現場に座標系がありません：座標系を選んでください（例：EPSG:6677）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/gpkg_layers.py" line="328"/>
        <source>exists and is not a GeoPackage: give a new file or a GeoPackage (a site)</source>
        <translation>既にあるファイルで GeoPackage ではありません：新しいファイルか GeoPackage（現場ファイル）を指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="337"/>
        <source>give at least one epoch (an adjust output folder)</source>
        <translation>計測回（調整計算の出力フォルダー）を1つ以上指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="373"/>
        <source>no georeferencing (total-station coordinates of &gt;= 3 targets): only the face-view layers are written</source>
        <translation>座標変換がありません（3点以上のターゲットのトータルステーション座標）：正面図のレイヤだけを書き出します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="415"/>
        <source>heights are taken as given in {path} (no geoid conversion)</source>
        <translation>高さは {path} の値のまま使います（ジオイド変換はしません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="581"/>
        <source>the check points are the georeferencing targets ({path}): the check is not independent</source>
        <translation>検査点が座標変換のターゲット（{path}）と同じです：独立した検査になりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="368"/>
        <source>georeferencing</source>
        <translation>座標変換</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="564"/>
        <source>total-station points</source>
        <translation>トータルステーションの点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="670"/>
        <source>layers ready</source>
        <translation>レイヤの準備完了</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="286"/>
        <source>X = east, Y = north (--ts-xy en)</source>
        <translation>X = 東、Y = 北（--ts-xy en）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="286"/>
        <source>X = north, Y = east (--ts-xy ne)</source>
        <translation>X = 北、Y = 東（--ts-xy ne）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="286"/>
        <source>with the east and north columns exchanged</source>
        <translation>東と北の列を入れ替えたもの</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="405"/>
        <source>  NOT USED</source>
        <translation>  不使用</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/monitoring_job.py" line="67"/>
        <source>choose the map CRS of the total-station file</source>
        <translation>トータルステーションのファイルの地図座標系を選んでください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/compare_job.py" line="139"/>
        <source>epochs &apos;{reference}&apos; and &apos;{epoch}&apos; have fewer than 3 coded targets in common: whether their uncoded targets carry the same names could not be checked</source>
        <translation>計測回 '{reference}' と '{epoch}' に共通のコードターゲットが 3 点未満のため、コードなしターゲットの名前が一致しているかを確認できませんでした</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="1019"/>
        <source>two targets of epoch &apos;{epoch}&apos; would get the same name</source>
        <translation>計測回 '{epoch}' の 2 つのターゲットが同じ名前になってしまいます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="103"/>
        <source>epochs &apos;{reference}&apos; and &apos;{epoch}&apos; have {n} coded (or hand-named) target(s) in common; at least 3, not on one line, are needed to align them: give the epochs coded targets in common</source>
        <translation>計測回 '{reference}' と '{epoch}' に共通のコードターゲット（または手動で命名したターゲット）は {n} 点です。位置合わせには一直線上にない 3 点以上が必要です：両計測回に共通のコードターゲットを設けてください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="177"/>
        <source>no other epoch of the site has an adjustment run to name the targets of &apos;{epoch}&apos; after</source>
        <translation>'{epoch}' のターゲットの命名に使える、調整計算済みの計測回がこの現場に他にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="191"/>
        <source>the ratio of the second nearest target must be at least 1</source>
        <translation>2 番目に近いターゲットとの距離比は 1 以上にしてください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="196"/>
        <source>the tolerance must be a positive distance (m)</source>
        <translation>許容値は正の距離（m）にしてください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="204"/>
        <source>epoch &apos;{epoch}&apos; cannot be named after itself</source>
        <translation>計測回 '{epoch}' を自分自身に合わせて命名することはできません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="212"/>
        <source>aligning</source>
        <translation>位置合わせ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="282"/>
        <source>renaming</source>
        <translation>名前の変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/parallel.py" line="44"/>
        <source>the number of workers cannot be negative</source>
        <translation>ワーカー数は負にできません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/ringcodes.py" line="571"/>
        <source>at most 15 terms</source>
        <translation>項は最大 15 個です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="149"/>
        <source>photo &apos;{image_names}&apos; has only {per_img} target(s) (at least {MIN_POINTS_PER_PHOTO} needed) and was left out</source>
        <translation>写真 '{image_names}' のターゲットは {per_img} 点だけです（{MIN_POINTS_PER_PHOTO} 点以上必要）。この写真を除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="161"/>
        <source>target &apos;{target_names}&apos; is seen in one photo only and was left out</source>
        <translation>ターゲット '{target_names}' は1枚の写真にしか写っていないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="233"/>
        <source>unknown datum &apos;{datum}&apos; (use {value})</source>
        <translation>不明なデータム '{datum}' です（{value} のいずれかを指定してください）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="270"/>
        <source>control point &apos;{target_names}&apos; is not intersected by the photos alone (fewer than two rays); it cannot be checked</source>
        <translation>基準点 '{target_names}' は写真だけでは前方交会できません（光線が2本未満）。検査できません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="313"/>
        <source>no usable observation is left (every photo has fewer than {MIN_POINTS_PER_PHOTO} targets or every target fewer than two rays)</source>
        <translation>使える観測が残っていません（どの写真もターゲットが {MIN_POINTS_PER_PHOTO} 点未満か、どのターゲットも光線が2本未満です）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="435"/>
        <source>data snooping stopped after {rounds} rounds with observations still above its level |w| &gt; {level:.2f} (the round limit)</source>
        <translation>データスヌーピングは {rounds} 回で打ち切りました（回数の上限）。棄却水準 |w| &gt; {level:.2f} を超える観測がまだ残っています</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="444"/>
        <source>target &apos;{target_names}&apos;: its rays do not intersect (nearly parallel); it was left out</source>
        <translation>ターゲット '{target_names}'：光線がほぼ平行で交わらないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="461"/>
        <source>target &apos;{target_names}&apos; could not be intersected and was left out</source>
        <translation>ターゲット '{target_names}' は前方交会できなかったため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="474"/>
        <source>the adjustment did not converge in {iterations} iterations</source>
        <translation>調整計算は {iterations} 回の反復で収束しませんでした</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="479"/>
        <source>sigma0 is {sigma0:.1f}: the residuals are that many times the image sigma; either that sigma is too optimistic or the adjustment has not found the solution (start values far from it, a lens far from its nominal values, blunders): check the residuals before using the coordinates</source>
        <translation>σ0 が {sigma0:.1f} です（残差が画像座標の標準偏差のその倍の大きさです）。その標準偏差が小さすぎるか、調整計算が解に達していません（初期値が解から遠い、レンズが公称値から大きく外れている、過誤がある）。座標を使う前に残差を確認してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="488"/>
        <source>camera &apos;{cam}&apos;: parameters {p} and {q} are correlated ({rho:.3f})</source>
        <translation>カメラ '{cam}'：内部標定要素 {p} と {q} の相関が高い（{rho:.3f}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="737"/>
        <source>scale bar {bar} was left out: its target {target_names} has no usable ray</source>
        <translation>スケールバー {bar} を除外しました：そのターゲット {target_names} に使える光線がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="755"/>
        <source>the scale bars {value} contradict each other (scale bar {bar}: adjusted {adjusted_m:.6g} m, residual {v_m:.4g} m, w = {w:.1f}) and the data cannot tell which is wrong: check their lengths and end targets</source>
        <translation>スケールバー {value} が互いに矛盾しています（スケールバー {bar}：調整値 {adjusted_m:.6g} m、残差 {v_m:.4g} m、w = {w:.1f}）。どちらが誤りかデータからは判断できません：長さと両端のターゲットを確認してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="763"/>
        <source>scale bar {bar} disagrees with the network: adjusted {adjusted_m:.6g} m, residual {v_m:.4g} m (w = {w:.1f}); it was rejected</source>
        <translation>スケールバー {bar} はネットワークと合いません：調整値 {adjusted_m:.6g} m、残差 {v_m:.4g} m（w = {w:.1f}）。棄却しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="787"/>
        <source>scale bar {bar} fails its test: adjusted {adjusted_m:.6g} m, residual {v_m:.4g} m (w = {w:.1f})</source>
        <translation>スケールバー {bar} は検定に合格しません：調整値 {adjusted_m:.6g} m、残差 {v_m:.4g} m（w = {w:.1f}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="810"/>
        <source>{n} target(s) are far less precise than the others (3D sigma more than {ratio:g} x the median {value}) and are left out of the datum and of the summary&apos;s sigma: {names}{more}</source>
        <translation>{n} 点のターゲットは他よりはるかに精度が低く（3次元標準偏差が中央値 {value} の {ratio:g} 倍超）、データムと集計の標準偏差から除外しました：{names}{more}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="836"/>
        <source>{n} target(s) are seen under an intersection angle below {min_angle_deg:.0f}° (weak geometry): {names}{more}</source>
        <translation>{n} 点のターゲットは交会角が {min_angle_deg:.0f}° 未満です（弱い幾何条件）：{names}{more}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/approximations.py" line="166"/>
        <source>photo &apos;{image_names}&apos; could not be resected</source>
        <translation>写真 '{image_names}' は後方交会できませんでした</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/approximations.py" line="185"/>
        <source>photo &apos;{image_names}&apos; sees too few oriented targets and was left out</source>
        <translation>写真 '{image_names}' には標定済みのターゲットが少なすぎるため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/approximations.py" line="299"/>
        <source>the best photo pair ('{image_names}', '{image_names2}') has a small parallax ({ang:.1f}°); the approximate values may be poor</source>
        <translation>最良の写真の組（'{image_names}'、'{image_names2}'）でも視差が小さい（{ang:.1f}°）ため、概略値が不正確なおそれがあります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/camera_model.py" line="291"/>
        <source>sigma of &apos;{name}&apos; must be positive</source>
        <translation>'{name}' の標準偏差は正の値が必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="63"/>
        <source>{n} control point(s) ({value}) cannot fix the datum: three or more not on one line are needed (or use --datum inner-points with scale bars)</source>
        <translation>基準点 {n} 点（{value}）ではデータムを固定できません：一直線上にない3点以上が必要です（またはスケールバーと --datum inner-points を使ってください）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="71"/>
        <source>the control points {points} lie on one line ({lateral:.3g} m from a line over {x:.3g} m): they do not fix the rotation about it; add a control point away from that line, or use --datum inner-points with scale bars</source>
        <translation>基準点 {points} はほぼ一直線上にあります（長さ {x:.3g} m の直線から {lateral:.3g} m）：その直線まわりの回転が決まりません。直線から離れた基準点を追加するか、スケールバーと --datum inner-points を使ってください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="192"/>
        <source>control point &apos;{names}&apos; disagrees with the photogrammetric network and the other control points by {value} (test {t_del:.3g} &gt; {limit:.3g}); it was used as a tie point only</source>
        <translation>基準点 '{names}' は写真測量ネットワークおよび他の基準点と {value} 食い違います（検定量 {t_del:.3g} &gt; {limit:.3g}）。タイポイントとしてのみ使いました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="211"/>
        <source>the control points do not fit the photogrammetric network (residuals {x:.3g} × their sigma; worst: {worst}): {why} — check their coordinates and names</source>
        <translation>基準点が写真測量ネットワークに合いません（残差が標準偏差の {x:.3g} 倍、最大：{worst}）：{why} — 座標と名前を確認してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="218"/>
        <source>the control points fit the photogrammetric network {x:.3g} × worse than their sigma and the free network's precision predict (worst: {worst}); check the control or give it realistic sigmas</source>
        <translation>基準点と写真測量ネットワークの合い方が、基準点の標準偏差と自由網の精度から予想されるより {x:.3g} 倍悪くなっています（最大：{worst}）。基準点を確認するか、現実的な標準偏差を与えてください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="256"/>
        <source>the control fixes the network weakly: its geometry alone gives the targets a sigma of up to {x:.3g} m against an internal precision of {internal:.3g} m; {shape} — add control points that surround the targets</source>
        <translation>基準点によるネットワークの固定が弱い：基準点の配置だけでターゲットに最大 {x:.3g} m の標準偏差が生じます（内部精度は {internal:.3g} m）。{shape} — ターゲットを囲むように基準点を追加してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/crs.py" line="47"/>
        <source>not a coordinate reference system: {text!r} ({msg})</source>
        <translation>座標系ではありません：{text!r}（{msg}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/crs.py" line="54"/>
        <source>{text} ({name}) is not a projected CRS: give a projected one in metres, e.g. EPSG:6669-6687 (JGD2011 / Japan Plane Rectangular CS I-XIX)</source>
        <translation>{text}（{name}）は投影座標系ではありません：メートル単位の投影座標系を指定してください（例：EPSG:6669〜6687、JGD2011 / 平面直角座標系 I〜XIX）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/crs.py" line="62"/>
        <source>{text} ({name}) does not have its axes in metres</source>
        <translation>{text}（{name}）の軸はメートル単位ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/crs.py" line="69"/>
        <source>{text} has no authority code (EPSG:NNNN)</source>
        <translation>{text} には機関コード（EPSG:NNNN）がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/dlt.py" line="33"/>
        <source>the 3D DLT needs at least 6 known points, got {n}</source>
        <translation>3次元 DLT には既知点が6点以上必要です（{n} 点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/dlt.py" line="89"/>
        <source>the planar DLT needs at least 4 known points, got {n}</source>
        <translation>平面 DLT には既知点が4点以上必要です（{n} 点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/errors.py" line="26"/>
        <source>{path}:{line}: field &apos;{field}&apos;: {problem}</source>
        <translation>{path}:{line}: 項目 '{field}'：{problem}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/errors.py" line="30"/>
        <source>{path}:{line}: {problem}</source>
        <translation>{path}:{line}: {problem}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/errors.py" line="33"/>
        <source>{path}: field &apos;{field}&apos;: {problem}</source>
        <translation>{path}: 項目 '{field}'：{problem}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/errors.py" line="36"/>
        <source>{path}: {problem}</source>
        <translation>{path}: {problem}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/errors.py" line="39"/>
        <source>field &apos;{field}&apos;: {problem}</source>
        <translation>項目 '{field}'：{problem}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/faceframe.py" line="61"/>
        <source>the face frame needs at least 3 targets, got {n}</source>
        <translation>法面の座標系には3点以上のターゲットが必要です（{n} 点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="305"/>
        <source>the georeferencing transformation is similarity or rigid, not {kind!r}</source>
        <translation>座標変換の種類は similarity（相似変換）か rigid（剛体変換）です（{kind!r} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="338"/>
        <source>georeferencing needs at least 3 targets with total-station coordinates that the photogrammetry also has; found {n} ({value})</source>
        <translation>座標変換には、トータルステーション座標があり写真測量にもあるターゲットが3点以上必要です（{n} 点：{value}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="388"/>
        <source>georeferencing target {names} does not fit the others: its residual predicted from them is {x:.1f} mm (test {test:.1f} &gt; {crit:.1f})</source>
        <translation>座標変換のターゲット {names} は他と合いません：他の点から予測した残差は {x:.1f} mm です（検定量 {test:.1f} &gt; {crit:.1f}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="416"/>
        <source>the 3 georeferencing targets do not fit one {kind} transformation (RMS {x:.1f} mm against an expected {x2:.1f} mm; residuals {detail}), and with 3 targets the wrong one cannot be identified: check the coordinates, or give a fourth target</source>
        <translation>座標変換の3点のターゲットが1つの {kind} 変換に合いません（RMS {x:.1f} mm、予想 {x2:.1f} mm。残差 {detail}）。3点では誤ったターゲットを特定できません：座標を確認するか、4点目のターゲットを追加してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="425"/>
        <source>the georeferencing targets fit {sigma0:.1f} times worse than their stated sigmas (RMS {x:.1f} mm; residuals {detail})</source>
        <translation>座標変換のターゲットの合い方が、指定した標準偏差より {sigma0:.1f} 倍悪くなっています（RMS {x:.1f} mm。残差 {detail}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/outputs.py" line="41"/>
        <source>&apos;{folder}&apos; is a file, so no folder can be made under it</source>
        <translation>'{folder}' はファイルなので、その下にフォルダーを作れません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/outputs.py" line="50"/>
        <source>cannot write in the folder &apos;{folder}&apos; ({strerror})</source>
        <translation>フォルダー '{folder}' に書き込めません（{strerror}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/outputs.py" line="105"/>
        <source>cannot write: {value}</source>
        <translation>書き込めません：{value}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/parallel.py" line="80"/>
        <source>mode must be one of {value}, not {mode!r}</source>
        <translation>mode は {value} のいずれかである必要があります（{mode!r} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="46"/>
        <source>unknown colour channel &apos;{channel}&apos; ({channel2})</source>
        <translation>不明な色チャンネル '{channel}' です（{channel2}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="134"/>
        <source>cannot read the photo: {strerror}</source>
        <translation>写真を読み込めません：{strerror}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="155"/>
        <source>the photo is {shape}×{shape2} px: too small to hold a target (at least {min_side_px} px a side)</source>
        <translation>写真が {shape}×{shape2} 画素しかなく、ターゲットを写すには小さすぎます（一辺 {min_side_px} 画素以上が必要）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="101"/>
        <source>{msg} (photo &apos;{name}&apos; skipped)</source>
        <translation>{msg}（写真 '{name}' を飛ばしました）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="70"/>
        <source>photo '{name}' is {res}×{res2} px but camera '{name2}' is {width_px}×{height_px} px</source>
        <translation>写真 '{name}' は {res}×{res2} 画素ですが、カメラ '{name2}' は {width_px}×{height_px} 画素です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="84"/>
        <source>{name}: {n} targets ({coded} coded)</source>
        <translation>{name}: ターゲット {n} 個（コードターゲット {coded} 個）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="91"/>
        <source>none of the {n} photos could be read (first: {unread})</source>
        <translation>{n} 枚の写真のどれも読み込めませんでした（最初の写真：{unread}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="129"/>
        <source>oriented {n} of {n2} photos from {n3} coded targets (RMS {rms_px:.2f} px, calib {calib})</source>
        <translation>コードターゲット {n3} 個から写真 {n2} 枚中 {n} 枚を標定（RMS {rms_px:.2f} 画素、内部標定要素 {calib}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="154"/>
        <source>matched {tracks} uncoded targets ({matched_detections} detections); {ambiguous_points} ambiguous point(s) and {ambiguous_rays} ambiguous ray(s) left out</source>
        <translation>コードなしターゲット {tracks} 個を対応付け（検出 {matched_detections} 件）、曖昧な点 {ambiguous_points} 個と曖昧な光線 {ambiguous_rays} 本を除外</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="224"/>
        <source>scale bar(s) {value} of the library not seen in two photos</source>
        <translation>ライブラリのスケールバー {value} は2枚以上の写真に写っていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/pipeline.py" line="239"/>
        <source>perspective eccentricity: {observations} observations of {targets} targets corrected, RMS {rms_px:.4f} px, max {max_px:.4f} px</source>
        <translation>透視偏心: ターゲット {targets} 個の観測 {observations} 件を補正、RMS {rms_px:.4f} 画素、最大 {max_px:.4f} 画素</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="37"/>
        <source>not UTF-8 text ({reason})</source>
        <translation>UTF-8 のテキストではありません（{reason}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="42"/>
        <source>not valid JSON: {msg}</source>
        <translation>正しい JSON ではありません：{msg}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/textfile.py" line="79"/>
        <source>cannot read: {strerror}</source>
        <translation>読み込めません：{strerror}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="66"/>
        <source>missing in {where}</source>
        <translation>{where} にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="73"/>
        <source>&apos;{obj}&apos; is not a number ({where})</source>
        <translation>'{obj}' は数値ではありません（{where}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="79"/>
        <source>&apos;{obj}&apos; is not a finite number ({where})</source>
        <translation>'{obj}' は有限の数値ではありません（{where}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="85"/>
        <source>must be positive ({where})</source>
        <translation>正の値が必要です（{where}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="90"/>
        <source>&apos;{obj}&apos; is not a whole number ({where})</source>
        <translation>'{obj}' は整数ではありません（{where}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="114"/>
        <source>{key}[{k}] must be an object {{...}}</source>
        <translation>{key}[{k}] はオブジェクト {{...}} である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="126"/>
        <source>must be [X, Y, Z] ({where})</source>
        <translation>[X, Y, Z] である必要があります（{where}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="131"/>
        <source>must be finite numbers ({where})</source>
        <translation>有限の数値である必要があります（{where}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="160"/>
        <source>target &apos;{name}&apos; listed twice (first at {first})</source>
        <translation>ターゲット '{name}' が2回あります（最初は {first}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="167"/>
        <source>at least 6 targets are needed, found {n}</source>
        <translation>ターゲットが6点以上必要です（{n} 点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="193"/>
        <source>{where} aims at its own position (no viewing direction)</source>
        <translation>{where} は自分の位置を向いています（視線方向がありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="200"/>
        <source>must be a non-empty list of angles ({where})</source>
        <translation>空でない角度のリストである必要があります（{where}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="209"/>
        <source>{where} looks straight along the Y axis: the angles omega, phi, kappa are undefined there (phi = ±90°); aim it slightly off the vertical</source>
        <translation>{where} は Y 軸の真上を向いています：そこでは角度 omega、phi、kappa が定まりません（phi = ±90°）。鉛直から少しずらして向けてください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="221"/>
        <source>only {n_targets} target(s) fall inside two photos or more (at least 6 are needed): check the stations&apos; positions and aims against the targets</source>
        <translation>2枚以上の写真に入るターゲットが {n_targets} 点しかありません（6点以上必要）：撮影点の位置と向きをターゲットと照らし合わせて確認してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="236"/>
        <source>{where} must be an object {{...}}</source>
        <translation>{where} はオブジェクト {{...}} である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="243"/>
        <source>{where}: unknown target, or one not seen in two photos</source>
        <translation>{where}：不明なターゲットか、2枚以上の写真に写っていないターゲットです</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="249"/>
        <source>{where}: a scale bar needs two different targets</source>
        <translation>{where}：スケールバーには異なる2点のターゲットが必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/preanalysis.py" line="290"/>
        <source>unknown datum {datum!r} (inner-points or inner-all)</source>
        <translation>不明なデータム {datum!r} です（inner-points または inner-all）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="41"/>
        <source>missing column(s) {value} in the header (found: {found}){hint}</source>
        <translation>見出し行に列 {value} がありません（あった列：{found}）{hint}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/sima.py" line="67"/>
        <source>&apos;{text}&apos; is not a number</source>
        <translation>'{text}' は数値ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/sima.py" line="71"/>
        <source>&apos;{text}&apos; is not a finite number</source>
        <translation>'{text}' は有限の数値ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="196"/>
        <source>must be positive, got {text}</source>
        <translation>正の値が必要です（{text}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="218"/>
        <source>camera &apos;{name}&apos; listed twice (first on line {seen})</source>
        <translation>カメラ '{name}' が2回あります（最初は {seen} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="247"/>
        <source>image &apos;{name}&apos; listed twice (first on line {seen})</source>
        <translation>写真 '{name}' が2回あります（最初は {seen} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="255"/>
        <source>camera &apos;{cam}&apos; is not in the cameras file</source>
        <translation>カメラ '{cam}' はカメラファイルにありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="266"/>
        <source>&apos;{epoch}&apos; is not an ISO 8601 date/time</source>
        <translation>'{epoch}' は ISO 8601 の日付・時刻ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="363"/>
        <source>image &apos;{img}&apos; is not in the images file</source>
        <translation>写真 '{img}' は写真ファイルにありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="375"/>
        <source>column {col:.2f} is outside photo '{img}' (0 … {n})</source>
        <translation>列座標 {col:.2f} が写真 '{img}' の範囲外です（0 … {n}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="382"/>
        <source>row {row:.2f} is outside photo '{img}' (0 … {n})</source>
        <translation>行座標 {row:.2f} が写真 '{img}' の範囲外です（0 … {n}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="393"/>
        <source>target &apos;{tgt}&apos; measured twice in photo &apos;{img}&apos; (first on line {seen})</source>
        <translation>ターゲット '{tgt}' が写真 '{img}' で2回測定されています（最初は {seen} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="419"/>
        <source>target &apos;{t}&apos; has no image observation</source>
        <translation>ターゲット '{t}' には画像観測がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="434"/>
        <source>the scale bar {a}-{b} of {length:g} m is listed twice (first on line {seen})</source>
        <translation>長さ {length:g} m のスケールバー {a}-{b} が2回あります（最初は {seen} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="459"/>
        <source>control target &apos;{t}&apos; listed twice (first on line {seen})</source>
        <translation>基準点 '{t}' が2回あります（最初は {seen} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="475"/>
        <source>{path}, line {line}: control point &apos;{t}&apos; is in no photo; it was left out</source>
        <translation>{path}、{line} 行目：基準点 '{t}' はどの写真にも写っていないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/simulate.py" line="201"/>
        <source>target {name} is not in photo {j}</source>
        <translation>ターゲット {name} は写真 {j} に写っていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/solver.py" line="367"/>
        <source>camera &apos;{camera}&apos; parameter {parameter}</source>
        <translation>カメラ '{camera}' のパラメータ {parameter}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/solver.py" line="372"/>
        <source>photo &apos;{photo}&apos; {unknown}</source>
        <translation>写真 '{photo}' の {unknown}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/solver.py" line="377"/>
        <source>target &apos;{target}&apos; {coordinate}</source>
        <translation>ターゲット '{target}' の {coordinate}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/solver.py" line="386"/>
        <source>the normal equations are singular (the network does not determine every unknown); weakest: {weakest}. Check the datum (control points or scale bars), fix camera parameters the photos cannot determine, or add photos</source>
        <translation>正規方程式が特異です（ネットワークがすべての未知数を決められません）。最も弱いもの：{weakest}。データム（基準点またはスケールバー）を確認するか、写真で決まらないカメラパラメータを固定するか、写真を追加してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/solver.py" line="463"/>
        <source>iteration {it}</source>
        <translation>反復 {it}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/solver.py" line="474"/>
        <source>{n} observation(s) lie behind their photo, e.g. target &apos;{target_names}&apos; in photo &apos;{image_names}&apos;</source>
        <translation>{n} 件の観測が写真の後ろ側にあります（例：写真 '{image_names}' のターゲット '{target_names}'）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/alignment.py" line="207"/>
        <source>reference points are collinear or coincident: the {u}-parameter alignment is not determined</source>
        <translation>参照点が一直線上にあるか重なっています：{u} パラメータの位置合わせが決まりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/alignment.py" line="228"/>
        <source>reference point(s) {value} not in both epochs</source>
        <translation>参照点 {value} が両方の計測回にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/alignment.py" line="234"/>
        <source>too few common points to align: {n} (need at least {min_points}; reference {label}, epoch {label2})</source>
        <translation>位置合わせに使える共通点が少なすぎます：{n} 点（{min_points} 点以上必要。基準計測回 {label}、計測回 {label2}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/alignment.py" line="266"/>
        <source>no congruent set of at least {min_points} reference points found; the alignment uses the last {n} points and is unreliable</source>
        <translation>{min_points} 点以上の合同な参照点の組が見つかりません。位置合わせは最後に残った {n} 点を使っており、信頼できません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/displacement.py" line="220"/>
        <source>familywise must be one of {value} (got {familywise!r})</source>
        <translation>familywise は {value} のいずれかである必要があります（{familywise!r}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/analysis.py" line="180"/>
        <source>line {ta}-{tb}: target not in both epochs</source>
        <translation>測線 {ta}-{tb}：ターゲットが両方の計測回にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/analysis.py" line="222"/>
        <source>rule {r!r}: the survey cannot support this alarm for some targets (minimal detectable displacement at the family-wise level larger than the threshold)</source>
        <translation>規則 {r!r}：一部のターゲットではこの計測でこの警報を裏付けられません（ファミリーワイズ水準での最小検出変位がしきい値より大きい）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/displacement.py" line="72"/>
        <source>familywise must be one of {value} (got {method!r})</source>
        <translation>familywise は {value} のいずれかである必要があります（{method!r}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="78"/>
        <source>expected an ISO 8601 date string, got {text!r}</source>
        <translation>ISO 8601 の日付文字列が必要です（{text!r}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="89"/>
        <source>not an ISO 8601 date/time: {text!r}</source>
        <translation>ISO 8601 の日付・時刻ではありません：{text!r}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="112"/>
        <source>duplicate target {name!r} (first on line {line})</source>
        <translation>ターゲット {name!r} が重複しています（最初は {line} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="151"/>
        <source>target {t!r} of points.csv has no covariance row</source>
        <translation>points.csv のターゲット {t!r} に共分散の行がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="161"/>
        <source>covariance of {t!r} is not positive definite</source>
        <translation>{t!r} の共分散が正定値ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="184"/>
        <source>sigma0 must be a positive number, got {sigma0!r}</source>
        <translation>σ0 は正の数値である必要があります（{sigma0!r}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/epochs.py" line="228"/>
        <source>epoch dates out of order: {value} is not after {value2} ({value3}); give the reference first and the epochs in time order</source>
        <translation>計測回の日付の順序が正しくありません：{value} が {value2} より後ではありません（{value3}）。基準計測回を先に、計測回を時刻順に指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/rules.py" line="159"/>
        <source>threshold must be a positive number ({UNITS})</source>
        <translation>threshold は正の数値である必要があります（{UNITS}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/strain.py" line="68"/>
        <source>strain needs at least 3 common targets, got {n}</source>
        <translation>ひずみには共通のターゲットが3点以上必要です（{n} 点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tscheck.py" line="49"/>
        <source>target {t!r} of the pair {a}-{b} is not in the photogrammetric points</source>
        <translation>ペア {a}-{b} のターゲット {t!r} が写真測量の点にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tscheck.py" line="56"/>
        <source>pair {a}-{b} has no total-station distance and no TS coordinates for both targets</source>
        <translation>ペア {a}-{b} にはトータルステーションの距離も、両ターゲットの TS 座標もありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tscheck.py" line="67"/>
        <source>targets {a} and {b} have the same photogrammetric coordinates</source>
        <translation>ターゲット {a} と {b} の写真測量座標が同じです</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tscheck.py" line="125"/>
        <source>a 3D similarity to the total-station frame needs at least 3 common targets, found {n}</source>
        <translation>トータルステーション座標系への3次元相似変換には共通のターゲットが3点以上必要です（{n} 点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="64"/>
        <source>the X,Y order is auto, ne (X north) or en (X east), not {xy_order!r}</source>
        <translation>X,Y の順序は auto、ne（X が北）、en（X が東）のいずれかです（{xy_order!r} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="83"/>
        <source>no target column (one of {value}) in the header (found: {value2})</source>
        <translation>見出し行にターゲットの列（{value} のいずれか）がありません（あった列：{value2}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="91"/>
        <source>no height column (H, Z or height) in the header (found: {value})</source>
        <translation>見出し行に高さの列（H、Z、height）がありません（あった列：{value}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="122"/>
        <source>no coordinate columns: give E,N,H, N,E,H or X,Y,H (found: {value})</source>
        <translation>座標の列がありません：E,N,H、N,E,H、X,Y,H のいずれかを指定してください（あった列：{value}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="153"/>
        <source>target &apos;{t}&apos; listed twice (first on line {lines})</source>
        <translation>ターゲット '{t}' が2回あります（最初は {lines} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/aruco.py" line="14"/>
        <source>unknown ArUco dictionary {name!r}</source>
        <translation>不明な ArUco 辞書 {name!r} です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/coded_check.py" line="229"/>
        <source>coded target {dropped} is a misread of {kept} in {rays_dropped} photo(s) ({where}): {dropped} dropped, its observations given to {value}</source>
        <translation>コードターゲット {dropped} は {rays_dropped} 枚の写真で {kept} の読み違いです（{where}）：{dropped} を除き、その観測を {value} に付け替えました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/coded_check.py" line="238"/>
        <source>photo &apos;{image}&apos;: the target read as {read_as} is {residual_px:.1f} px from that target&apos;s other rays (tolerance {tol_px:.2f} px): {detail}</source>
        <translation>写真 '{image}'：{read_as} と読んだターゲットはそのターゲットの他の光線から {residual_px:.1f} 画素離れています（許容 {tol_px:.2f} 画素）：{detail}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/coded_check.py" line="238"/>
        <source>given to {now}</source>
        <translation>{now} に付け替えました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/detection.py" line="846"/>
        <source>polarity must be bright, dark or auto, not {polarity!r}</source>
        <translation>極性は bright、dark、auto のいずれかである必要があります（{polarity!r} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/matching.py" line="105"/>
        <source>orientation from the coded targets did not converge (RMS {rms:.2f} px)</source>
        <translation>コードターゲットからの標定が収束しませんでした（RMS {rms:.2f} 画素）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/matching.py" line="111"/>
        <source>the photos cannot be oriented from the coded targets: {last}</source>
        <translation>コードターゲットから写真を標定できません：{last}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/matching.py" line="121"/>
        <source>photo &apos;{image_names}&apos; could not be oriented from the coded targets; its uncoded targets are not matched</source>
        <translation>写真 '{image_names}' はコードターゲットから標定できませんでした。この写真のコードなしターゲットは対応付けていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/matching.py" line="253"/>
        <source>more than {max_hypotheses} candidate matches: the orientation is too poor or the tolerance ({tol_px:.1f} px) too wide</source>
        <translation>対応候補が {max_hypotheses} を超えています：標定が悪すぎるか、許容値（{tol_px:.1f} 画素）が広すぎます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/photo_targets.py" line="36"/>
        <source>no path for image &apos;{image}&apos;</source>
        <translation>写真 '{image}' のパスがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/photo_targets.py" line="55"/>
        <source>unknown code family &apos;{c}&apos; ({known})</source>
        <translation>不明なコードファミリー '{c}' です（{known}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/photo_targets.py" line="63"/>
        <source>{a} and {same} have the same {KINDS}-sector ring and cannot be read together: use one</source>
        <translation>{a} と {same} は同じ {KINDS} 分割のリングを持つため同時に読み取れません：どちらか一方を使ってください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/photo_targets.py" line="76"/>
        <source>must be larger than --min-diameter-px ({min_diameter_px:g})</source>
        <translation>--min-diameter-px（{min_diameter_px:g}）より大きい必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/photo_targets.py" line="96"/>
        <source>unknown code family &apos;{c}&apos; ({value}, aruco[:DICT_4X4_50])</source>
        <translation>不明なコードファミリー '{c}' です（{value}、aruco[:DICT_4X4_50]）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/photo_targets.py" line="199"/>
        <source>the surface around the targets is bright and uneven (its brightness changes by {x:.1f} % of the targets&apos; contrast across a target&apos;s radius, median of {n} photos): this biases each target&apos;s centre the same way in every photo, which the adjustment cannot see, so the predicted sigmas may be optimistic (by 1.2-1.4x on rendered surveys of this kind); flash-lit retro-reflective targets or targets on a dark mask avoid it</source>
        <translation>ターゲットの周囲の面が明るく不均一です（ターゲット半径の範囲で明るさがターゲットのコントラストの {x:.1f} % 変化します。{n} 枚の写真の中央値）：これはどの写真でも各ターゲットの中心を同じ向きにずらし、調整計算では検出できないため、予測される標準偏差が楽観的になるおそれがあります（この種の描画した計測では 1.2〜1.4 倍）。フラッシュで照らした再帰反射ターゲットか、暗いマスク上のターゲットを使えば避けられます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/ringcodes.py" line="59"/>
        <source>unknown ring code family &apos;{kind}&apos; ({value})</source>
        <translation>不明なリングコードファミリー '{kind}' です（{value}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/ringcodes.py" line="113"/>
        <source>{value} ids run from 1 to {n}, not {ident}</source>
        <translation>{value} の ID は1から {n} までです（{ident} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/ringcodes.py" line="216"/>
        <source>{n} targets of {dot_diameter_mm:.1f} mm do not fit on one {page_mm:g}x{page_mm2:g} mm page (max {n2})</source>
        <translation>{dot_diameter_mm:.1f} mm のターゲット {n} 点は {page_mm:g}x{page_mm2:g} mm の1ページに収まりません（最大 {n2} 点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/ringcodes.py" line="301"/>
        <source>families with the same ring ({value}) cannot be read together: their tables share codes</source>
        <translation>同じリング（{value}）のファミリーは同時に読み取れません：コード表が重なっています</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/sheet_identification.py" line="149"/>
        <source>controls {value} not found</source>
        <translation>識別マーク {value} が見つかりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/sheet_identification.py" line="229"/>
        <source>ambiguous: {n} and {n2} dots labelled by two control choices</source>
        <translation>あいまいです：2通りの識別マークの選び方でそれぞれ {n} 個と {n2} 個のドットにラベルが付きます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/compare_job.py" line="48"/>
        <source>epoch &apos;{name}&apos; has no adjustment run yet: adjust it first</source>
        <translation>計測回 '{name}' はまだ調整計算されていません：先に調整計算してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/compare_job.py" line="57"/>
        <source>the run of epoch &apos;{name}&apos; holds no target</source>
        <translation>計測回 '{name}' の計算結果にはターゲットがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/compare_job.py" line="85"/>
        <source>the reference epoch &apos;{reference}&apos; is also among the compared ones</source>
        <translation>基準計測回 '{reference}' が比較する計測回にも含まれています</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/compare_job.py" line="111"/>
        <source>compare: {latest} against {label}: {n} target(s) moved significantly; management level {level}</source>
        <translation>比較: {latest}（基準 {label}）: 有意に変位したターゲット {n} 個、管理レベル {level}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/compare_job.py" line="128"/>
        <source>the uncoded targets of epoch &apos;{epoch}&apos; are not named after those of &apos;{reference}&apos;: {n} target(s) of the same name lie more than {limit:.3f} m apart after the alignment on the coded targets ({targets}); name them after the reference first (Name targets after the reference)</source>
        <translation>計測回 '{epoch}' のコードなしターゲットは '{reference}' のものに合わせて命名されていません：コードターゲットで位置合わせした後、同じ名前のターゲット {n} 点が {limit:.3f} m 以上離れています（{targets}）。先に基準計測回に合わせて命名してください（基準計測回に合わせてターゲットを命名）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="59"/>
        <source>must be positive, not {value}</source>
        <translation>正の値が必要です（{value} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="64"/>
        <source>--min-contrast is a fraction of the full scale, 0 to 1, not {min_contrast:g}</source>
        <translation>--min-contrast はフルスケールに対する割合（0〜1）です（{min_contrast:g} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="82"/>
        <source>image &apos;{name}&apos; listed twice</source>
        <translation>写真 '{name}' が2回あります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="113"/>
        <source>{name}: {n} targets ({coded} coded){detail}</source>
        <translation>{name}：ターゲット {n} 点（コードターゲット {coded} 点）{detail}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/detect_job.py" line="113"/>
        <source>, {small} below the {min_diameter_px:.0f} px size rule left out</source>
        <translation>、大きさの規則 {min_diameter_px:.0f} 画素未満の {small} 点を除外</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="154"/>
        <source>not the alignment of a compare output ({msg})</source>
        <translation>計測回比較の出力の位置合わせではありません（{msg}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="231"/>
        <source>similarity or rigid, not {transform!r}</source>
        <translation>similarity（相似変換）か rigid（剛体変換）を指定してください（{transform!r} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="236"/>
        <source>must be positive, not {ts_sigma_mm}</source>
        <translation>正の値が必要です（{ts_sigma_mm} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="550"/>
        <source>reading {folder}</source>
        <translation>{folder} を読み込み中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="301"/>
        <source>writing {out}</source>
        <translation>{out} を書き込み中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="52"/>
        <source>must be a whole number of {least} or more, not {value}</source>
        <translation>{least} 以上の整数が必要です（{value} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="58"/>
        <source>must lie between 0 and 1 (exclusive), not {level}</source>
        <translation>0 より大きく 1 より小さい値が必要です（{level} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="124"/>
        <source>{n} epoch(s): a forecast needs at least {n2} (--min-points {min_points} velocities, each over --smooth {smooth} intervals)</source>
        <translation>計測回は {n} 回です：予測には {n2} 回以上が必要です（--min-points {min_points} 個の速度、それぞれ --smooth {smooth} 区間）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="153"/>
        <source>forecast: failure {failure_time} ({x:g}% interval {lower} .. {value})</source>
        <translation>予測: 崩壊時期 {failure_time}（{x:g}% 区間 {lower} 〜 {value}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="159"/>
        <source>forecast: refused: {reason}</source>
        <translation>破壊時刻予測：行いません：{reason}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/gpkg_layers.py" line="353"/>
        <source>cannot write the GeoPackage: {msg}</source>
        <translation>GeoPackage に書き込めません：{msg}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="250"/>
        <source>target &apos;{target}&apos; is not among the photogrammetric targets of the reference epoch {label}: left out</source>
        <translation>ターゲット '{target}' は基準計測回 {label} の写真測量のターゲットにありません：除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="257"/>
        <source>georeferencing needs at least 3 targets that are both in this file and in the reference epoch {label}; found {n} ({value}){detail}</source>
        <translation>座標変換には、このファイルと基準計測回 {label} の両方にあるターゲットが3点以上必要です（{n} 点：{value}）{detail}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="257"/>
        <source>none</source>
        <translation>なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="257"/>
        <source>; not in the photogrammetry: {targets}</source>
        <translation>。写真測量にないもの：{targets}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="257"/>
        <source>&apos;{target}&apos; (line {line})</source>
        <translation>'{target}'（{line} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="292"/>
        <source>the georeferencing residuals are large (RMS {x:.1f} mm) but with east and north exchanged they would be {x2:.1f} mm: the columns were read as {columns}; the file seems to have {other}</source>
        <translation>座標変換の残差が大きく（RMS {x:.1f} mm）、東と北を入れ替えると {x2:.1f} mm になります：列は {columns} として読みましたが、ファイルは {other} のようです</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="317"/>
        <source>{path}: with 3 targets east and north read the wrong way round would fit as well (a triangle and its mirror image are congruent): check that the columns are {value}, or give a fourth target</source>
        <translation>{path}：ターゲットが3点では、東と北を逆に読んでも同じように合います（三角形とその鏡像は合同です）：列が {value} であることを確認するか、4点目のターゲットを追加してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="345"/>
        <source>the reference epoch of the comparison, {reference}, is not among the epochs given ({value})</source>
        <translation>比較の基準計測回 {reference} が、指定した計測回（{value}）の中にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="387"/>
        <source>the georeferencing targets fix the transformation weakly: its own uncertainty reaches {x:.1f} mm at target {targets} (targets nearly on one line or far from the others?)</source>
        <translation>座標変換のターゲットによる変換の決まり方が弱く、変換そのものの不確かさがターゲット {targets} で {x:.1f} mm に達します（ターゲットがほぼ一直線上にあるか、他から遠く離れている？）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="395"/>
        <source>georeferencing ({transform}, {n} targets): residual RMS {rms:.1f} mm (E {rms_e:.1f}, N {rms_n:.1f}, H {rms_h:.1f}){detail}</source>
        <translation>座標変換（{transform}、ターゲット {n} 点）：残差 RMS {rms:.1f} mm（E {rms_e:.1f}、N {rms_n:.1f}、H {rms_h:.1f}）{detail}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="395"/>
        <source>; left out: {targets}</source>
        <translation>、除外：{targets}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="405"/>
        <source>  {target:&lt;10} rE {rE_mm:+6.1f}  rN {rN_mm:+6.1f}  rH {rH_mm:+6.1f}  r {r_mm:5.1f} mm  (predicted from the others: {loo_r_mm:5.1f} mm){detail}</source>
        <translation>  {target:&lt;10} rE {rE_mm:+6.1f}  rN {rN_mm:+6.1f}  rH {rH_mm:+6.1f}  r {r_mm:5.1f} mm  （他の点からの予測：{loo_r_mm:5.1f} mm）{detail}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="461"/>
        <source>the exaggeration must be positive, not {exag}</source>
        <translation>拡大率は正の値が必要です（{exag} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="606"/>
        <source>{path}:{lines}: check point &apos;{t}&apos; is not among the photogrammetric targets</source>
        <translation>{path}:{lines}：検査点 '{t}' は写真測量のターゲットにありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="618"/>
        <source>total-station check: {n} points, RMS {rms_mm:.1f} mm, {n_out} outlier(s)</source>
        <translation>トータルステーションによる検査：{n} 点、RMS {rms_mm:.1f} mm、外れ値 {n_out} 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/photo_edits.py" line="253"/>
        <source>photo &apos;{photo}&apos; has &apos;{new_target}&apos; already</source>
        <translation>写真 '{photo}' にはすでに '{new_target}' があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/run_report.py" line="284"/>
        <source>epoch &apos;{epoch}&apos; has no run {run_id}</source>
        <translation>計測回 '{epoch}' には計算結果 {run_id} がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="552"/>
        <source>made by a newer rockphoto (site schema {version}, this one reads up to {SCHEMA_VERSION})</source>
        <translation>新しい rockphoto で作られています（現場スキーマ {version}。このバージョンが読めるのは {SCHEMA_VERSION} まで）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="651"/>
        <source>camera &apos;{name}&apos; is used by {n} photo(s); give them another camera first</source>
        <translation>カメラ '{name}' は {n} 枚の写真で使われています。先にそれらの写真に別のカメラを割り当ててください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="672"/>
        <source>&apos;{date}&apos; is not an ISO 8601 date/time</source>
        <translation>'{date}' は ISO 8601 の日付・時刻ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="692"/>
        <source>no epoch &apos;{name}&apos; in this site</source>
        <translation>この現場には計測回 '{name}' がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="782"/>
        <source>unknown source &apos;{source}&apos; (use {value})</source>
        <translation>不明な出所 '{source}' です（{value} のいずれかを指定してください）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="932"/>
        <source>scale bar {start}-{end}: a target is in no photo of epoch &apos;{epoch}&apos;; it was left out</source>
        <translation>スケールバー {start}-{end}：ターゲットが計測回 '{epoch}' のどの写真にも写っていないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="1031"/>
        <source>run {run_id} is not a run of epoch &apos;{epoch}&apos;</source>
        <translation>計算結果 {run_id} は計測回 '{epoch}' のものではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="1044"/>
        <source>epoch &apos;{epoch}&apos; already holds target(s) {value}, which are not renamed</source>
        <translation>計測回 '{epoch}' には名前を変更しないターゲット {value} が既にあります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="192"/>
        <source>{path}: epoch &apos;{epoch}&apos; has a photo named &apos;{name}&apos; already; it was left out</source>
        <translation>{path}：計測回 '{epoch}' にはすでに '{name}' という名前の写真があるため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="404"/>
        <source>photo &apos;{name}&apos;: {msg}</source>
        <translation>写真 '{name}'：{msg}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="118"/>
        <source>the coded targets common to epochs &apos;{reference}&apos; and &apos;{epoch}&apos; ({epoch2}) lie (nearly) on one line: they cannot align the epochs</source>
        <translation>計測回 '{reference}' と '{epoch}' に共通のコードターゲット（{epoch2}）が（ほぼ）一直線上にあるため、計測回を位置合わせできません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="218"/>
        <source>coded target &apos;{t}&apos; does not fit the others after the alignment ({x:.1f} mm): it was left out of the alignment</source>
        <translation>コードターゲット '{t}' は位置合わせ後に他と合いません（{x:.1f} mm）：位置合わせから除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="251"/>
        <source>{n} target(s) of epoch &apos;{epoch}&apos; are near more than one target of &apos;{reference}&apos;, or not each other&apos;s nearest ({value}): they got names no other target uses</source>
        <translation>計測回 '{epoch}' のターゲット {n} 点は '{reference}' の複数のターゲットに近いか、互いに最近傍ではありません（{value}）：他のターゲットが使っていない名前を付けました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="260"/>
        <source>{n} target(s) of epoch &apos;{epoch}&apos; have no target of &apos;{reference}&apos; within {tol:.3f} m ({value}): they got names no other target uses</source>
        <translation>計測回 '{epoch}' のターゲット {n} 点は {tol:.3f} m 以内に '{reference}' のターゲットがありません（{value}）：他のターゲットが使っていない名前を付けました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="270"/>
        <source>target &apos;{t}&apos; was renamed in epoch &apos;{epoch}&apos;, but the site&apos;s scale bars or control points name it too: they were left as they are</source>
        <translation>ターゲット '{t}' は計測回 '{epoch}' で名前を変更しましたが、現場のスケールバーまたは基準点もこの名前を使っています：それらはそのままにしました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/target_names.py" line="287"/>
        <source>named the targets of {epoch} after {reference}: {n} matched, {n2} new name(s), {n3} ambiguous; alignment RMS {x:.1f} mm on {n4} coded target(s)</source>
        <translation>{epoch} のターゲットを {reference} に合わせて命名：対応 {n} 点、新しい名前 {n2} 点、あいまい {n3} 点；コードターゲット {n4} 点での位置合わせ RMS {x:.1f} mm</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="64"/>
        <source>target &apos;{t}&apos; is not in the photogrammetric points</source>
        <translation>ターゲット '{t}' は写真測量の点にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="97"/>
        <source>must be 0 or more, not {value}</source>
        <translation>0以上である必要があります（{value} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="102"/>
        <source>must be positive, not {k}</source>
        <translation>正の値が必要です（{k} は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="122"/>
        <source>only {n} of its targets are in the photogrammetric points {points} (at least 2 are needed)</source>
        <translation>そのターゲットのうち写真測量の点 {points} にあるのは {n} 点だけです（2点以上必要）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="163"/>
        <source>tscheck: {pairs} pairs, RMS {rms_mm:.2f} mm, {n} outlier(s){detail}</source>
        <translation>トータルステーション照合：{pairs} 組、RMS {rms_mm:.2f} mm、外れ値 {n} 個{detail}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/compare.py" line="60"/>
        <source>joint set &apos;{name}&apos; listed twice (first on line {first})</source>
        <translation>節理群 '{name}' が2回記載されています（最初は {first} 行目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/compare.py" line="67"/>
        <source>dip must be 0..90, got {dip:g}</source>
        <translation>傾斜は 0～90 である必要があります（{dip:g}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/compare.py" line="73"/>
        <source>no joint set listed</source>
        <translation>節理群が記載されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/compare.py" line="83"/>
        <source>the smallest angle of a triangle is at most 60°, so {min_angle:g} leaves no triangle</source>
        <translation>三角形の最小角は 60° 以下なので、{min_angle:g} では三角形が残りません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/compare.py" line="89"/>
        <source>a friction angle is below 90°</source>
        <translation>摩擦角は 90° 未満です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/compare.py" line="106"/>
        <source>line pairs are given as A-B,C-D (got {item!r})</source>
        <translation>測線の組は A-B,C-D の形で指定します（{item!r}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/compare.py" line="112"/>
        <source>line {line} needs two different targets</source>
        <translation>測線 {line} には異なる2つのターゲットが必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/compare.py" line="125"/>
        <source>--slope is DIP,DIPDIR in degrees, dip 0..90 (got {slope!r})</source>
        <translation>--slope は 傾斜,傾斜方向 を度で指定します。傾斜は 0～90（{slope!r}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="41"/>
        <source>&apos;{part}&apos; is not an id or a range a-b</source>
        <translation>'{part}' は番号でも範囲 a-b でもありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="46"/>
        <source>range &apos;{part}&apos; runs backwards</source>
        <translation>範囲 '{part}' が逆順です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="51"/>
        <source>&apos;{part}&apos;: ids start at 1</source>
        <translation>'{part}'：番号は 1 から始まります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="56"/>
        <source>&apos;{part}&apos;: more than 10000 ids</source>
        <translation>'{part}'：番号が 10000 個を超えています</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="62"/>
        <source>no id given</source>
        <translation>番号が指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="74"/>
        <source>&apos;{text}&apos; is not A4, A3 or WIDTHxHEIGHT</source>
        <translation>'{text}' は A4、A3、幅x高さ のいずれでもありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="79"/>
        <source>&apos;{text}&apos;: the page sides must be positive millimetres</source>
        <translation>'{text}'：用紙の辺は正のミリメートル値である必要があります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="91"/>
        <source>unknown kind &apos;{kind}&apos; ({value})</source>
        <translation>不明な種類 '{kind}' です（{value}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="99"/>
        <source>{kind} has ids 1 … {available}; {bad} is out of range</source>
        <translation>{kind} の番号は 1 … {available} です。{bad} は範囲外です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/sheet.py" line="107"/>
        <source>a {dot_mm:.1f} mm target does not fit on the page</source>
        <translation>{dot_mm:.1f} mm のターゲットは用紙に収まりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/control.py" line="250"/>
        <source>they lie nearly on one line ({lateral:.3g} m from it over {length:.3g} m)</source>
        <translation>基準点がほぼ一直線上にあります（長さ {length:.3g} m にわたり直線から {lateral:.3g} m）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="399"/>
        <source>{msg}; it is left out of the transformation</source>
        <translation>{msg}。座標変換から除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="83"/>
        <source>too few epochs: {n} (need at least {n2} for {min_points} smoothed velocities)</source>
        <translation>計測回が少なすぎます：{n} 回（平滑化した速度 {min_points} 個には {n2} 回以上必要）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="94"/>
        <source>not accelerating: the velocity reached its minimum {n} epoch(s) before the end; need {min_points} velocities in the accelerating phase</source>
        <translation>加速していません：速度は最後より {n} 計測回前に最小になりました。加速段階に速度が {min_points} 個必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="101"/>
        <source>displacement not increasing in the latest phase (velocity &lt;= 0)</source>
        <translation>最新の段階で変位が増えていません（速度 &lt;= 0）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="116"/>
        <source>not accelerating: slope of inverse velocity is not significantly negative (slope {b:.3g}, p = {p:.3g})</source>
        <translation>加速していません：逆速度の傾きが有意に負ではありません（傾き {b:.3g}、p = {p:.3g}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="152"/>
        <source>accelerating: inverse velocity decreasing linearly</source>
        <translation>加速中：逆速度が直線的に減少しています</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/forecast.py" line="155"/>
        <source>{reason}; the fitted failure time precedes the last observation</source>
        <translation>{reason}。当てはめた破壊時刻は最後の観測より前です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="99"/>
        <source>{e} = east, {n} = north, {h} = height (by their labels)</source>
        <translation>{e} = 東、{n} = 北、{h} = 高さ（列名による）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="107"/>
        <source>X = north, Y = east, {h} = height</source>
        <translation>X = 北、Y = 東、{h} = 高さ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="111"/>
        <source>X = east, Y = north, {h} = height</source>
        <translation>X = 東、Y = 北、{h} = 高さ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="118"/>
        <source>{columns} (the CRS&apos;s axis order; --ts-xy says otherwise)</source>
        <translation>{columns}（座標系の軸の順序。--ts-xy で変更できます）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/targets/coded_check.py" line="223"/>
        <source>its point lies {distance:.1f} mm from it</source>
        <translation>その点がそのターゲットから {distance:.1f} mm の位置にあります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="338"/>
        <source>pixel size unknown: no focal-plane resolution in the EXIF and camera {camera} is not in the camera table ({table})</source>
        <translation>画素サイズ不明：EXIF に焦点面解像度がなく、カメラ {camera} はカメラ表（{table}）にありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="338"/>
        <source>(no Make/Model)</source>
        <translation>（Make/Model なし）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="346"/>
        <source>focal length unknown: no FocalLength in the EXIF; enter c_mm (the lens&apos;s focal length) by hand</source>
        <translation>焦点距離不明：EXIF に FocalLength がありません。c_mm（レンズの焦点距離）を手で入力してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="317"/>
        <source>export: {n} layers written to {path} ({layers}); arrows ×{factor:g}</source>
        <translation>書き出し：{n} 個のレイヤーを {path} に書き込みました（{layers}）。矢印 ×{factor:g}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/job.py" line="52"/>
        <source>ja or en, not &apos;{value}&apos;</source>
        <translation>ja か en を指定してください（'{value}' は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/layout.py" line="50"/>
        <source>a4 or a3, not &apos;{value}&apos;</source>
        <translation>a4 か a3 を指定してください（'{value}' は不可）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/job.py" line="58"/>
        <source>give --site or --epochs</source>
        <translation>現場（--site）か計測回（--epochs）を指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/layout.py" line="98"/>
        <source>cannot read the report template: {reason}</source>
        <translation>報告書のテンプレートを読めません：{reason}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/layout.py" line="106"/>
        <source>not a QGIS print layout template (.qpt)</source>
        <translation>QGIS の印刷レイアウトのテンプレート（.qpt）ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/layout.py" line="111"/>
        <source>the report template has no item with the id {ids}</source>
        <translation>報告書のテンプレートに ID {ids} のアイテムがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/layout.py" line="562"/>
        <source>the PDF could not be written (QGIS export error {code})</source>
        <translation>PDF を書き出せませんでした（QGIS の書き出しエラー {code}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="475"/>
        <source>the site has no adjusted epoch: adjust one first</source>
        <translation>現場に調整計算済みの計測回がありません：先に調整計算を行ってください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="481"/>
        <source>the site has no epoch &apos;{epoch}&apos; (it has: {names})</source>
        <translation>現場に計測回 '{epoch}' がありません（あるのは {names}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="563"/>
        <source>this epoch folder is not one of the comparison&apos;s epochs ({epochs})</source>
        <translation>この計測回フォルダは比較の計測回（{epochs}）に含まれていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="580"/>
        <source>the first epoch folder must be the comparison&apos;s reference epoch &apos;{reference}&apos;</source>
        <translation>最初の計測回フォルダは比較の基準計測回 '{reference}' でなければなりません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/report_content.py" line="588"/>
        <source>give the compare output folder of these epochs</source>
        <translation>これらの計測回の比較出力フォルダを指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/report.py" line="43"/>
        <source>give --compare with result folders, not with --site</source>
        <translation>--compare は結果フォルダと一緒に指定してください（現場の --site とは併用できません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/report.py" line="65"/>
        <source>needs QGIS: run it with the Python that has PyQGIS (/usr/bin/python3 on Debian)</source>
        <translation>QGIS が必要です：PyQGIS のある Python（Debian では /usr/bin/python3）で実行してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/adjustment.py" line="546"/>
        <source>robust start</source>
        <translation>ロバスト推定による過誤の事前除去</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/approximations.py" line="227"/>
        <source>the network falls apart into {n} parts that cannot be joined (the first two share {shared} target(s)): {parts}; adjust each part on its own, or add photos that see targets of both</source>
        <translation>ネットワークが結合できない {n} つの部分に分かれています（最初の二つに共通のターゲットは {shared} 個）: {parts}。部分ごとに調整計算するか、両方のターゲットが写る写真を追加してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/approximations.py" line="263"/>
        <source>all photos seem taken from one camera position (photos &apos;{a}&apos; and &apos;{b}&apos; differ by a turn of the camera only, their rays by {mrad:.1f} mrad at most): the targets cannot be intersected; take the photos from two or more positions some distance apart</source>
        <translation>すべての写真が同じカメラ位置から撮影されているようです（写真 '{a}' と '{b}' はカメラの向きが違うだけで、光線の差は最大 {mrad:.1f} mrad）。ターゲットを前方交会できません。離れた二か所以上の位置から撮影してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/camera_check.py" line="24"/>
        <source>camera '{camera}': {value:g} mm looks 1000× too large (typed in micrometres? that is {fixed:g} mm)</source>
        <translation>カメラ '{camera}': {value:g} mm は 1000 倍大きすぎるようです（マイクロメートルで入力しましたか？ それなら {fixed:g} mm です）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/camera_check.py" line="24"/>
        <source>camera '{camera}': {value:g} mm looks 1000× too small (typed in metres? that is {fixed:g} mm)</source>
        <translation>カメラ '{camera}': {value:g} mm は 1000 倍小さすぎるようです（メートルで入力しましたか？ それなら {fixed:g} mm です）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/camera_check.py" line="37"/>
        <source>{value:g} px is not a plausible photo side (1 to {most} px)</source>
        <translation>{value:g} px は写真の辺の長さとしてありえません（1〜{most} px）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/camera_check.py" line="43"/>
        <source>{value:g} {unit} is not plausible ({low:g} to {high:g} {unit})</source>
        <translation>{value:g} {unit} はありえない値です（{low:g}〜{high:g} {unit}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/camera_check.py" line="48"/>
        <source>a sensor {sensor:.4g} mm wide behind c = {c:g} mm sees {fov:.3g}°, which no frame camera does: check pixel_size_mm and c_mm</source>
        <translation>幅 {sensor:.4g} mm の撮像素子と c = {c:g} mm では画角が {fov:.3g}° となり、フレームカメラではありえません。pixel_size_mm と c_mm を確認してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/camera_check.py" line="71"/>
        <source>camera &apos;{camera}&apos;: {problem}</source>
        <translation>カメラ '{camera}': {problem}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/camera_model.py" line="284"/>
        <source>unknown interior parameter &apos;{name}&apos; (known: {value}, or the groups {groups})</source>
        <translation>不明な内部標定要素 '{name}' です（使えるもの：{value}、またはグループ {groups}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="249"/>
        <source>its east and north columns exchanged</source>
        <translation>東と北が入れ替わった列</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="251"/>
        <source>the total-station points fit the photogrammetric ones only as a mirror image (RMS {rms:.0f} mm; mirrored {mirror:.1f} mm): with east and north exchanged the RMS is {swapped:.1f} mm; the columns were read as {columns}: the file seems to have {other}</source>
        <translation>トータルステーション点は写真測量の点と鏡像としてしか合いません（RMS {rms:.0f} mm、鏡像では {mirror:.1f} mm）：東と北を入れ替えると RMS は {swapped:.1f} mm です。列は {columns} として読みましたが、ファイルは {other} のようです</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/georef.py" line="258"/>
        <source>the total-station points fit the photogrammetric ones only as a mirror image (RMS {rms:.0f} mm; mirrored {mirror:.1f} mm): one of their axes is reversed (the columns were read as {columns}); check the columns and their signs</source>
        <translation>トータルステーション点は写真測量の点と鏡像としてしか合いません（RMS {rms:.0f} mm、鏡像では {mirror:.1f} mm）：軸の一つが逆向きです（列は {columns} として読みました）。列とその符号を確認してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/input_paths.py" line="10"/>
        <source>a named pipe (FIFO)</source>
        <translation>名前付きパイプ（FIFO）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/input_paths.py" line="10"/>
        <source>a device</source>
        <translation>デバイス</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/input_paths.py" line="10"/>
        <source>a socket</source>
        <translation>ソケット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/input_paths.py" line="10"/>
        <source>a folder</source>
        <translation>フォルダー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/input_paths.py" line="35"/>
        <source>is {kind}, not a file: give a file</source>
        <translation>{kind}であり、ファイルではありません。ファイルを指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/jobs.py" line="49"/>
        <source>holds an earlier pipeline&apos;s result ({files}) that this adjustment would not replace, so the folder would mix two runs: give another --out, or that folder&apos;s observations.csv as --observations</source>
        <translation>以前のパイプラインの結果（{files}）があり、この調整計算では置き換えられないため、フォルダー内に二つの実行結果が混在します。別の --out を指定するか、そのフォルダーの observations.csv を --observations に指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/lens_selection.py" line="197"/>
        <source>lens model: {group} estimated (significant: F = {f:.1f}, p = {p:.2g}, camera &apos;{camera}&apos;)</source>
        <translation>レンズモデル：{group} を推定しました（有意：F = {f:.1f}、p = {p:.2g}、カメラ '{camera}'）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/lens_selection.py" line="203"/>
        <source>lens model: {group} left out: its parameters cannot be told apart from the others with these photos ({pair} correlated {rho:.4f})</source>
        <translation>レンズモデル：{group} は除きました。これらの写真ではそのパラメータを他と区別できません（{pair} の相関 {rho:.4f}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/outputs.py" line="78"/>
        <source>is {kind}: a result would replace it; give the path of a file or folder</source>
        <translation>{kind}です。結果で置き換えられてしまうため、ファイルかフォルダーのパスを指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="142"/>
        <source>the photo file is empty (0 bytes)</source>
        <translation>写真ファイルが空です（0 バイト）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="163"/>
        <source>{bad} of the photo&apos;s {total} pixel values are not numbers (NaN or infinite): fill them or export the photo again</source>
        <translation>写真の {total} 個の画素値のうち {bad} 個が数値ではありません（NaN または無限大）。値を埋めるか写真を書き出し直してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="423"/>
        <source>the photos of camera &apos;{camera}&apos; carry no body serial number: one camera is proposed per photo series ({series}); give the photos of one body the same camera</source>
        <translation>カメラ「{camera}」の写真には本体のシリアル番号がありません。写真のシリーズごとに 1 台のカメラを提案します（{series}）。同じ本体で撮った写真には同じカメラを指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/photos.py" line="439"/>
        <source>{n} photo(s) of camera '{camera}' ({first}…) have no focal length in their EXIF: enter the focal length of the lens (mm)</source>
        <translation>カメラ「{camera}」の写真 {n} 枚（{first}…）の EXIF に焦点距離がありません。レンズの焦点距離（mm）を入力してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/project_files.py" line="169"/>
        <source>cannot be read as CSV ({reason}): not a rockphoto table?</source>
        <translation>CSV として読めません（{reason}）。rockphoto の表ではないのでは？</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/residual_pattern.py" line="136"/>
        <source>in the corners</source>
        <translation>四隅に</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/residual_pattern.py" line="138"/>
        <source>along the edges</source>
        <translation>周辺部に</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/residual_pattern.py" line="139"/>
        <source>in the centre</source>
        <translation>中央部に</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/residual_pattern.py" line="149"/>
        <source>try the extended model (--calib extended)</source>
        <translation>拡張モデル（--calib extended）を試してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/residual_pattern.py" line="151"/>
        <source>estimate b1,b2 or the extended model (--calib extended)</source>
        <translation>b1,b2 または拡張モデル（--calib extended）を推定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/residual_pattern.py" line="164"/>
        <source>camera &apos;{camera}&apos;: the lens model leaves a systematic pattern of {size:.3f} px {where} ({cells} image cell(s) with significant mean residuals): {hint}</source>
        <translation>カメラ '{camera}'：レンズモデルが{where}{size:.3f} px の系統的なパターンを残しています（平均残差が有意な画像セル {cells} 個）：{hint}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/residual_pattern.py" line="171"/>
        <source>camera &apos;{camera}&apos;: the lens model leaves a systematic pattern of {size:.3f} px {where} ({cells} image cell(s) with significant mean residuals) that even the extended model does not take; the stated precision is optimistic</source>
        <translation>カメラ '{camera}'：レンズモデルが{where}{size:.3f} px の系統的なパターンを残しています（平均残差が有意な画像セル {cells} 個）。拡張モデルでも取り除けないため、示された精度は楽観的です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/residual_pattern.py" line="181"/>
        <source>camera '{camera}': residuals of neighbouring targets correlate (ρ = {rho:.2f}); the stated σ assumes independent image errors and is a lower bound (a split check, --split-check, measures by how much)</source>
        <translation>カメラ '{camera}'：隣接するターゲットの残差が相関しています（ρ = {rho:.2f}）。示された σ は画像誤差の独立を仮定しており、下限値です（どの程度かは分割検査 --split-check で測れます）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/sima.py" line="61"/>
        <source>A01 record without {axis}</source>
        <translation>A01 レコードに {axis} がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/sima.py" line="87"/>
        <source>A01 record without point number or name</source>
        <translation>A01 レコードに点番号も点名もありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/sima.py" line="95"/>
        <source>no coordinate record (A01) in this SIMA file</source>
        <translation>この SIMA ファイルに座標レコード（A01）がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/sima.py" line="130"/>
        <source>the name &apos;{name}&apos; cannot be written in Shift_JIS (SIMA)</source>
        <translation>名前 '{name}' は Shift_JIS で書けません（SIMA）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/split_check.py" line="53"/>
        <source>split check by {key}: the two independent parts ({na} and {nb} photos) agree on {n} targets to {ratio:.2f} times their stated σ (X {rx:.2f}, Y {ry:.2f}, Z {rz:.2f}); about 1 means the stated precision holds, above it the stated σ is optimistic by about that factor</source>
        <translation>{key} による分割検査：独立な二つの部分（写真 {na} 枚と {nb} 枚）は {n} 個のターゲットで示された σ の {ratio:.2f} 倍で一致しました（X {rx:.2f}、Y {ry:.2f}、Z {rz:.2f}）。約 1 なら示された精度は妥当で、それより大きければ示された σ はほぼその倍率だけ楽観的です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/split_check.py" line="98"/>
        <source>the split check by station needs an adjusted network</source>
        <translation>撮影点による分割検査には調整済みのネットワークが必要です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/split_check.py" line="101"/>
        <source>unknown split-check key &apos;{key}&apos; (use {known})</source>
        <translation>不明な分割検査のキー '{key}'（{known} を使ってください）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/split_check.py" line="117"/>
        <source>the split check by {key} needs at least two groups of photos; all photos are in one ({group})</source>
        <translation>{key} による分割検査には写真のグループが二つ以上必要ですが、すべての写真が一つ（{group}）に属しています</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/split_check.py" line="151"/>
        <source>the split check needs at least {k} targets that both parts determine; they share {n}</source>
        <translation>分割検査には両方の部分で決まるターゲットが {k} 個以上必要ですが、共通は {n} 個です</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/textfile.py" line="46"/>
        <source>starts with a UTF-8 byte-order mark but is not UTF-8 text (byte {byte})</source>
        <translation>UTF-8 の BOM で始まりますが UTF-8 のテキストではありません（{byte} バイト目）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/textfile.py" line="57"/>
        <source>neither UTF-8 nor Shift_JIS (CP932) text (byte {byte}: {reason})</source>
        <translation>UTF-8 のテキストでも Shift_JIS（CP932）のテキストでもありません（{byte} バイト目：{reason}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/textfile.py" line="90"/>
        <source>{path}: read as {encoding}</source>
        <translation>{path}：{encoding} として読みました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="114"/>
        <source>{columns} (no CRS given; --crs or --ts-xy says otherwise)</source>
        <translation>{columns}（座標系の指定なし。--crs または --ts-xy で変更できます）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="159"/>
        <source>{path}:{line}: point &apos;{name}&apos; has no height (H); it is left out</source>
        <translation>{path}:{line}：点 '{name}' に高さ（H）がないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="170"/>
        <source>no point of this SIMA file has a height (H)</source>
        <translation>この SIMA ファイルには高さ（H）のある点がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="175"/>
        <source>X = east, Y = north, H = height (SIMA, as --ts-xy en says)</source>
        <translation>X = 東、Y = 北、H = 高さ（SIMA、--ts-xy en の指定による）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/tsfile.py" line="178"/>
        <source>X = north, Y = east, H = height (SIMA)</source>
        <translation>X = 北、Y = 東、H = 高さ（SIMA）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="79"/>
        <source>a SIMA file holds map coordinates: georeference the targets first (--georef with --crs, or --epochs-in-crs)</source>
        <translation>SIMA ファイルには地図座標を書きます：先にターゲットを座標変換してください（--georef と --crs、または計測回がすでに地図座標系なら --epochs-in-crs）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="87"/>
        <source>no target of epoch &apos;{epoch}&apos; to write</source>
        <translation>計測回 '{epoch}' には書き出すターゲットがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="204"/>
        <source>the comparison was made from other epochs than --epochs (compared, not exported: {missing}; exported, not compared: {extra}): give the comparison&apos;s epochs or compare these</source>
        <translation>比較は --epochs とは別の計測回から作られています（比較済みで出力対象外: {missing}、出力対象で未比較: {extra}）。比較に使った計測回を指定するか、これらの計測回で比較し直してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/export_job.py" line="325"/>
        <source>export: {n} targets of epoch {epoch} written as SIMA (X = north, Y = east, Shift_JIS) to {path}</source>
        <translation>export：計測回 {epoch} のターゲット {n} 点を SIMA（X が北、Y が東、Shift_JIS）で {path} に書き出しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/forecast_job.py" line="46"/>
        <source>at most {most} replicates, not {value} (they would not fit in the memory)</source>
        <translation>反復回数は最大 {most} です。{value} は指定できません（メモリーに収まりません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="60"/>
        <source>the site is being written by another program; try again</source>
        <translation>現場ファイルは別のプログラムが書き込み中です。しばらくしてからもう一度実行してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="64"/>
        <source>the site file is read-only: it can be looked at, not changed</source>
        <translation>現場ファイルは読み取り専用です。表示はできますが変更はできません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="423"/>
        <source>cannot bring the site from schema {old} to {new}: {reason}</source>
        <translation>現場をスキーマ {old} から {new} へ更新できません：{reason}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_store.py" line="546"/>
        <source>field &apos;schema_version&apos;: &apos;{value}&apos; is not a whole number (the site&apos;s table rockphoto_site is damaged)</source>
        <translation>項目 'schema_version': '{value}' は整数ではありません（現場ファイルの rockphoto_site テーブルが壊れています）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/camera.py" line="60"/>
        <source>the focal length must be a positive number of millimetres</source>
        <translation>焦点距離は正の数（mm）で指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="232"/>
        <source>{photo}: the photo&apos;s EXIF gives no camera (no focal length or pixel size): choose or create its camera</source>
        <translation>{photo}：写真の EXIF からカメラが分かりません（焦点距離・画素サイズがありません）：カメラを選ぶか作成してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/ts_layer.py" line="43"/>
        <source>feature {fid} has no name</source>
        <translation>地物 {fid} に名前がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/ts_layer.py" line="47"/>
        <source>target &apos;{name}&apos; is in features {first} and {fid}</source>
        <translation>ターゲット '{name}' が地物 {first} と {fid} の両方にあります</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/ts_layer.py" line="53"/>
        <source>feature {fid} (&apos;{name}&apos;) has no point geometry</source>
        <translation>地物 {fid}（'{name}'）にポイントのジオメトリがありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/ts_layer.py" line="58"/>
        <source>{source}: feature {fid} (&apos;{name}&apos;) has no height ({field}); it is left out</source>
        <translation>{source}：地物 {fid}（'{name}'）に高さ（{field}）がないため除外しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/ts_layer.py" line="67"/>
        <source>no point with a name and a height in this layer</source>
        <translation>このレイヤには名前と高さのある点がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/ts_layer.py" line="78"/>
        <source>no transformation from the layer&apos;s CRS {src} to {dst} ({reason})</source>
        <translation>レイヤの座標系 {src} から {dst} への変換がありません（{reason}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/ts_layer.py" line="85"/>
        <source>the points cannot be transformed from {src} to {dst}</source>
        <translation>点を {src} から {dst} へ変換できません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="142"/>
        <source>no similarity to the total-station frame: {reason}</source>
        <translation>トータルステーション座標系への相似変換は求めていません：{reason}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="142"/>
        <source>no similarity to the total-station frame: it needs at least 3 targets not on one line, and only {n} ({names}) are in both; the distances alone are checked</source>
        <translation>トータルステーション座標系への相似変換は求めていません：一直線上にないターゲットが3点以上必要ですが、両方にあるのは {n} 点（{names}）だけです。距離だけを照合しました</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="171"/>
        <source>tscheck: {k} of the outlying pairs involve {target}: that point is off (distances without it: RMS {rms:.2f} mm)</source>
        <translation>tscheck：外れ値のペアのうち {k} 組が {target} を含みます。この点がずれています（この点を除いた距離の RMS {rms:.2f} mm）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="178"/>
        <source>, {target} left out</source>
        <translation>、{target} は除外</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/tscheck_job.py" line="180"/>
        <source>tscheck: similarity RMS {rms:.2f} mm on {n} points{left}</source>
        <translation>tscheck：相似変換の RMS {rms:.2f} mm（{n} 点）{left}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="106"/>
        <source>a PostgreSQL site name needs site=KEY (letters, digits, _ or -, at most 40)</source>
        <translation>PostgreSQL の現場名には site=キー が必要です（英字・数字・_・- で 40 文字まで）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="213"/>
        <source>the connection to the database was lost ({msg}); nothing of the unfinished change was saved</source>
        <translation>データベースとの接続が切れました（{msg}）。途中の変更は何も保存されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="219"/>
        <source>the database refused the request: {msg}</source>
        <translation>データベースが要求を拒否しました: {msg}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="225"/>
        <source>read-only: this database role may read the site but not change it; nothing was changed</source>
        <translation>読み取り専用: このデータベースロールは現場を読めますが変更できません。何も変更していません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="277"/>
        <source>PostgreSQL sites need psycopg2 (Debian: python3-psycopg2)</source>
        <translation>PostgreSQL の現場には psycopg2 が必要です（Debian: python3-psycopg2）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="287"/>
        <source>cannot connect to the database: {msg}</source>
        <translation>データベースに接続できません: {msg}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="372"/>
        <source>the database holds a site &apos;{site}&apos; already; open it or choose another key</source>
        <translation>このデータベースには現場 '{site}' がすでにあります。それを開くか、別のキーを選んでください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="420"/>
        <source>this database holds no rockphoto site</source>
        <translation>このデータベースには rockphoto の現場がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="428"/>
        <source>no site &apos;{site}&apos; in this database (it holds: {value})</source>
        <translation>このデータベースに現場 '{site}' はありません（あるのは: {value}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="450"/>
        <source>read-only: the site&apos;s schema {version} needs an upgrade to {SCHEMA_VERSION}, which this role may not do</source>
        <translation>読み取り専用: 現場スキーマ {version} は {SCHEMA_VERSION} への更新が必要ですが、このロールには更新の権限がありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="561"/>
        <source>epoch &apos;{epoch}&apos; was changed by {user} at {time}; reload the site and do it again (nothing of this change was saved)</source>
        <translation>計測回 '{epoch}' は {user} が {time} に変更しました。現場を読み込み直してからやり直してください（この変更は何も保存されていません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_copy.py" line="40"/>
        <source>the destination site is not empty; copy into a new site</source>
        <translation>コピー先の現場が空ではありません。新しい現場にコピーしてください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/commands/copy_site.py" line="25"/>
        <source>copied {n} rows into {site} ({tables})</source>
        <translation>{site} に {n} 行をコピーしました（{tables}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/jobs.py" line="68"/>
        <source>holds an adjustment&apos;s result ({files}) that this pre-analysis would not replace, so the folder would mix two runs: give another --out</source>
        <translation>調整計算の結果（{files}）があり、この事前解析では置き換えられないため、フォルダー内に二つの計算結果が混在します。別の --out を指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/datum.py" line="164"/>
        <source>targets with &gt;= {min_rays} rays and an intersection sigma within {max_ratio:g} x the median</source>
        <translation>{min_rays} 枚以上の写真に写り、前方交会の標準偏差が中央値の {max_ratio:g} 倍以内のターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/datum.py" line="167"/>
        <source>every intersected target (too few with &gt;= {min_rays} rays)</source>
        <translation>前方交会できたすべてのターゲット（{min_rays} 枚以上の写真に写るものが少なすぎるため）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/site_workflow.py" line="204"/>
        <source>{path}: named &apos;{name}&apos; (another photo of epoch &apos;{epoch}&apos; has the file name &apos;{file}&apos;)</source>
        <translation>{path}: '{name}' と命名しました（計測回 '{epoch}' の別の写真のファイル名が '{file}' のため）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/analysis.py" line="58"/>
        <source>the reference epoch {label} has no scale (no scale bar or control point in its adjustment): its displacements and management levels (thresholds in mm) cannot be given in mm; adjust it again with a scale bar or control points</source>
        <translation>基準計測回 {label} には縮尺がありません（調整計算にスケールバーも基準点もありません）：変位と管理レベル（しきい値は mm）を mm で示せません。スケールバーか基準点を入れて調整計算をやり直してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/core/deformation/analysis.py" line="68"/>
        <source>epoch {label} has no scale (no scale bar or control point): a rigid alignment would keep its arbitrary scale in the displacements; align it by the similarity (transform auto)</source>
        <translation>計測回 {label} には縮尺がありません（スケールバーも基準点もありません）：剛体変換で合わせると任意の縮尺が変位に残ります。相似変換（transform auto）で合わせてください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/map_layers.py" line="662"/>
        <source>the reference epoch {label} has no scale (no scale bar or control point) and no similarity georeferencing gives it one: the layers&apos; lengths are in its arbitrary unit, not in mm (their descriptions and field aliases say so)</source>
        <translation>基準計測回 {label} には縮尺がなく（スケールバーも基準点もありません）、相似変換によるジオリファレンスでも縮尺が与えられていません：レイヤーの長さは任意の単位で、mm ではありません（レイヤーの説明とフィールドの別名に記しています）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/pg_connections.py" line="46"/>
        <source>the authentication configuration &apos;{value}&apos; of the QGIS connection &apos;{name}&apos; cannot be read (is the master password set?)</source>
        <translation>QGIS の接続 '{name}' の認証設定 '{value}' を読めません（マスターパスワードは設定されていますか？）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/pg_connections.py" line="68"/>
        <source>no PostgreSQL connection '{name}' is saved in QGIS (Browser › PostgreSQL)</source>
        <translation>PostgreSQL の接続 '{name}' は QGIS に保存されていません（ブラウザ › PostgreSQL）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/app/postgis_store.py" line="77"/>
        <source>the QGIS connection '{value}' is known only inside QGIS; name the site with postgresql://… or service=… here</source>
        <translation>QGIS の接続 '{value}' は QGIS の中でしか使えません。ここでは postgresql://… か service=… で現場を指定してください</translation>
    </message>
</context>
<context>
    <name>EpochDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="68"/>
        <source>Edit epoch</source>
        <translation>計測回の編集</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="72"/>
        <source>e.g. 2026-10 or 1st survey</source>
        <translation>例：2026-10、第1回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="81"/>
        <source>e.g. overcast, 12 °C</source>
        <translation>例：曇り、12 °C</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="84"/>
        <source>Name:</source>
        <translation>名前：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="85"/>
        <source>Date and time:</source>
        <translation>日時：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="86"/>
        <source>Operator:</source>
        <translation>計測者：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="87"/>
        <source>Weather:</source>
        <translation>天候：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="88"/>
        <source>Notes:</source>
        <translation>備考：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="68"/>
        <source>New epoch</source>
        <translation>新しい計測回</translation>
    </message>
</context>
<context>
    <name>ExportLayersAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="69"/>
        <source>Export deformation layers (GeoPackage)</source>
        <translation>変状解析レイヤの出力（GeoPackage）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="72"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="78"/>
        <source>Writes the targets, camera stations, displacement arrows, strain triangles and total-station points of adjust (and compare) output folders as GeoPackage layers with default styles, in a projected CRS and in the face view (X along the face, Y up the dip, Z out of the face).</source>
        <translation>バンドル調整（と計測回比較）の出力フォルダから、ターゲット、撮影位置、変位ベクトル、ひずみの三角形、トータルステーションの点を、既定のスタイル付きの GeoPackage レイヤとして、投影座標系と正面図（X は法面に沿って水平、Y は傾斜方向の上向き、Z は法面の外向き）に書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="78"/>
        <source>Georeferencing: a 3D similarity (or rigid transformation) from at least 3 targets with total-station coordinates; the residual of every target and their RMS are reported and written to georef.json beside the GeoPackage, and a target that does not fit the others is named and left out.</source>
        <translation>座標変換：トータルステーション座標のある3点以上のターゲットから3次元相似変換（または剛体変換）を求めます。各ターゲットの残差とその RMS を表示し、GeoPackage と同じフォルダの georef.json に書き出します。他と合わないターゲットは名前を示して除外します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="78"/>
        <source>Total-station files: target,E,N,H or target,N,E,H are read by their labels; target,X,Y,H follows the CRS: under JGD2011 / Japan Plane Rectangular CS (EPSG:6669-6687) X is north and Y east. Heights are taken as given (no geoid conversion).</source>
        <translation>トータルステーションのファイル：target,E,N,H と target,N,E,H は列名どおりに読みます。target,X,Y,H は座標系に従い、JGD2011 / 平面直角座標系（EPSG:6669〜6687）では X が北、Y が東です。高さはファイルの値のまま使います（ジオイド変換はしません）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="78"/>
        <source>Without georeferencing only the face-view layers are written.</source>
        <translation>座標変換がない場合は正面図のレイヤだけを書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="97"/>
        <source>Epoch folders, the reference first (one per line or separated by &apos;;&apos;)</source>
        <translation>計測回フォルダ（基準計測回を先頭に、1行に1つ、または「;」区切り）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="100"/>
        <source>Compare output folder</source>
        <translation>計測回比較の出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="110"/>
        <source>Coordinate reference system</source>
        <translation>座標参照系</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="113"/>
        <source>Georeferencing transformation</source>
        <translation>座標変換の種類</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="113"/>
        <source>similarity (7 parameters)</source>
        <translation>相似変換（7パラメータ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="113"/>
        <source>rigid (6 parameters)</source>
        <translation>剛体変換（6パラメータ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="117"/>
        <source>X,Y columns of the total-station files</source>
        <translation>トータルステーションのファイルの X,Y 列</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="117"/>
        <source>by the CRS&apos;s axis order</source>
        <translation>座標系の軸の順序に従う</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="117"/>
        <source>X north, Y east</source>
        <translation>X が北、Y が東</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="117"/>
        <source>X east, Y north</source>
        <translation>X が東、Y が北</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="121"/>
        <source>Sigma of a total-station coordinate (mm)</source>
        <translation>トータルステーション座標の標準偏差（mm）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="124"/>
        <source>Arrow exaggeration (0: automatic)</source>
        <translation>矢印の拡大倍率（0：自動）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="127"/>
        <source>Error ellipses</source>
        <translation>誤差楕円</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="129"/>
        <source>Face-view layers</source>
        <translation>正面図のレイヤ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="131"/>
        <source>Open the layers when done</source>
        <translation>終了後にレイヤを開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="133"/>
        <source>GeoPackage</source>
        <translation>GeoPackage</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="138"/>
        <source>Georeferencing report</source>
        <translation>座標変換の報告</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="139"/>
        <source>Georeferencing residual RMS (mm)</source>
        <translation>座標変換の残差 RMS（mm）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="141"/>
        <source>Layers written</source>
        <translation>書き出したレイヤ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="148"/>
        <source>Give at least one epoch folder</source>
        <translation>計測回フォルダを1つ以上指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="155"/>
        <source>No output GeoPackage given</source>
        <translation>出力 GeoPackage が指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="170"/>
        <source>Georeferencing residual RMS {:.1f} mm</source>
        <translation>座標変換の残差 RMS {:.1f} mm</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="103"/>
        <source>Total-station coordinates for georeferencing (CSV or SIMA)</source>
        <translation>座標変換用のトータルステーション座標（CSV または SIMA）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="107"/>
        <source>Total-station points (*.csv *.txt *.sim *.SIM)</source>
        <translation>トータルステーション点 (*.csv *.txt *.sim *.SIM)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="107"/>
        <source>Total-station check points (CSV or SIMA)</source>
        <translation>トータルステーションの検査点（CSV または SIMA）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/export_algorithm.py" line="135"/>
        <source>Targets of the last epoch as SIMA (optional)</source>
        <translation>最後の計測回のターゲットを SIMA で出力（任意）</translation>
    </message>
</context>
<context>
    <name>FaceView</name>
    <message>
        <location filename="../rockphoto_plugin/gui/face_view.py" line="98"/>
        <source>RockPhoto face view</source>
        <translation>RockPhoto 正面図</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/face_view.py" line="107"/>
        <source>Zoom to the face</source>
        <translation>法面全体を表示</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/face_view.py" line="109"/>
        <source>Time series</source>
        <translation>経時変化</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/face_view.py" line="111"/>
        <source>Click a target or a strain triangle to see it over the epochs</source>
        <translation>ターゲットまたはひずみ三角形をクリックすると計測回ごとの経時変化を表示します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/face_view.py" line="33"/>
        <source>Face frame (local: X along the face, Y up the dip, m)</source>
        <translation>法面座標系（局所：X は法面に沿って水平、Y は傾斜の上向き、m）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/face_view.py" line="160"/>
        <source>Coordinates: {}</source>
        <translation>座標：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/face_view.py" line="163"/>
        <source>displacement arrows exaggerated ×{}</source>
        <translation>変位の矢印は ×{} に拡大</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/face_view.py" line="227"/>
        <source>Face view — {}</source>
        <translation>正面図 — {}</translation>
    </message>
</context>
<context>
    <name>ForecastAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="365"/>
        <source>Failure-time forecast (inverse velocity)</source>
        <translation>崩壊時刻予測（逆速度法）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="368"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="374"/>
        <source>Forecasts the failure time of one target by the inverse-velocity method (Fukuzono 1985) with a bootstrap prediction interval; when the series is not accelerating it refuses and gives the reason.</source>
        <translation>1つのターゲットの崩壊時刻を逆速度法（福囿 1985）で予測し、ブートストラップによる予測区間を付けます。系列が加速していない場合は予測せず、その理由を示します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="374"/>
        <source>Series: CSV with the columns time,displacement_m; time is ISO 8601 or days. The forecast times are given in the same form.</source>
        <translation>系列：列 time,displacement_m の CSV。time は ISO 8601 または日数です。予測時刻も同じ形式で出力します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="383"/>
        <source>Displacement series (CSV)</source>
        <translation>変位の時系列 (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="385"/>
        <source>Velocity over this many intervals</source>
        <translation>速度を求める区間数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="388"/>
        <source>Minimum number of points</source>
        <translation>最小点数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="391"/>
        <source>Prediction interval level</source>
        <translation>予測区間の信頼水準</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="395"/>
        <source>Bootstrap samples</source>
        <translation>ブートストラップ回数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="398"/>
        <source>Random seed</source>
        <translation>乱数シード</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="401"/>
        <source>Forecast file (JSON)</source>
        <translation>予測ファイル (JSON)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="401"/>
        <source>JSON files (*.json)</source>
        <translation>JSON ファイル (*.json)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="405"/>
        <source>Accelerating</source>
        <translation>加速中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="406"/>
        <source>Failure time</source>
        <translation>崩壊予測時刻</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="407"/>
        <source>Interval lower bound</source>
        <translation>予測区間の下限</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="408"/>
        <source>Interval upper bound</source>
        <translation>予測区間の上限</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="409"/>
        <source>Reason</source>
        <translation>理由</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="417"/>
        <source>No output file given</source>
        <translation>出力ファイルが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="424"/>
        <source>Fitting the inverse velocity</source>
        <translation>逆速度を当てはめ中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="428"/>
        <source>No forecast: {}</source>
        <translation>予測なし：{}</translation>
    </message>
</context>
<context>
    <name>JobTask</name>
    <message>
        <location filename="../rockphoto_plugin/gui/tasks.py" line="147"/>
        <source>The task ended without a result.</source>
        <translation>タスクは結果なしで終了しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/tasks.py" line="155"/>
        <source>Unexpected error ({0}): {1} — details in the RockPhoto log</source>
        <translation>予期しないエラー ({0}): {1} — 詳細は RockPhoto のログを参照</translation>
    </message>
</context>
<context>
    <name>MessageLine</name>
    <message>
        <location filename="../rockphoto_plugin/gui/message_line.py" line="57"/>
        <source>Details…</source>
        <translation>詳細…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/message_line.py" line="58"/>
        <source>The whole message</source>
        <translation>メッセージ全文</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/message_line.py" line="99"/>
        <source>RockPhoto message</source>
        <translation>RockPhoto メッセージ</translation>
    </message>
</context>
<context>
    <name>MonitoringLegend</name>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="52"/>
        <source>level I stable</source>
        <translation>管理レベル I 安定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="53"/>
        <source>level II caution</source>
        <translation>管理レベル II 注意</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="54"/>
        <source>level III abnormal</source>
        <translation>管理レベル III 異常</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="55"/>
        <source>level IV limit</source>
        <translation>管理レベル IV 限界</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="57"/>
        <source>reference epoch / no level</source>
        <translation>基準計測回／管理レベルなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="57"/>
        <source>area strain &lt; −1000 µε (shortening)</source>
        <translation>面積ひずみ &lt; −1000 µε（縮み）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="57"/>
        <source>area strain &gt; +1000 µε (extension)</source>
        <translation>面積ひずみ &gt; +1000 µε（伸び）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="57"/>
        <source>total station: georeferencing target</source>
        <translation>トータルステーション: 座標変換に使うターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="57"/>
        <source>total station: target left out (does not fit)</source>
        <translation>トータルステーション: 除外したターゲット（整合しない）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="57"/>
        <source>total station: check point</source>
        <translation>トータルステーション: 検査点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="57"/>
        <source>photogrammetry − total station within 3σ</source>
        <translation>写真測量 − トータルステーション 3σ 以内</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="57"/>
        <source>outlier (&gt; 3σ)</source>
        <translation>外れ値（&gt; 3σ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="88"/>
        <source>not significant (arrows ×{})</source>
        <translation>有意でない（矢印 ×{}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="90"/>
        <source>significant, {level} (arrows ×{x})</source>
        <translation>有意、{level}（矢印 ×{x}）</translation>
    </message>
</context>
<context>
    <name>MonitoringMap</name>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="34"/>
        <source>Displacements</source>
        <translation>変位</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="35"/>
        <source>Area strain</source>
        <translation>面積ひずみ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="36"/>
        <source>Targets</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="37"/>
        <source>Camera stations</source>
        <translation>カメラ位置</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="38"/>
        <source>Total-station points</source>
        <translation>トータルステーション点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="39"/>
        <source>Total-station distances</source>
        <translation>トータルステーション距離</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="40"/>
        <source>Error ellipses</source>
        <translation>誤差楕円</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="159"/>
        <source>RockPhoto — {}</source>
        <translation>RockPhoto — {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="164"/>
        <source>Map</source>
        <translation>地図</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/monitoring_map.py" line="165"/>
        <source>Face view</source>
        <translation>正面図</translation>
    </message>
</context>
<context>
    <name>PatternPlotCanvas</name>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="177"/>
        <source>No residual pattern computed for this run</source>
        <translation>この計算では残差パターンを求めていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="194"/>
        <source>{} px</source>
        <translation>{} px</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="205"/>
        <source>camera {0}: mean residual per image cell (shaded: significant)</source>
        <translation>カメラ {0}：画像セルごとの平均残差（網掛け：有意）</translation>
    </message>
</context>
<context>
    <name>PhotoView</name>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="181"/>
        <source>Epoch {} has no photo.</source>
        <translation>計測回 {} に写真がありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="195"/>
        <source>Targets</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="196"/>
        <source>Residuals</source>
        <translation>残差</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="217"/>
        <source>Pan and zoom</source>
        <translation>移動・ズーム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="217"/>
        <source>Pan with the mouse, zoom with the wheel or +/-</source>
        <translation>マウスで移動、ホイールまたは +/- でズーム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="219"/>
        <source>Add target</source>
        <translation>ターゲットを追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="219"/>
        <source>Click near a target: its sub-pixel centre is measured</source>
        <translation>ターゲットの近くをクリック: サブピクセル精度で中心を計測します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="221"/>
        <source>Move target</source>
        <translation>ターゲットを移動</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="221"/>
        <source>Drag a target to where it belongs</source>
        <translation>ターゲットを正しい位置へドラッグします</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="223"/>
        <source>Delete target</source>
        <translation>ターゲットを削除</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="223"/>
        <source>Click a target to delete its observation (or select it and press Delete)</source>
        <translation>クリックしたターゲットの観測を削除します (選択して Delete キーでも可)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="226"/>
        <source>Rename target</source>
        <translation>ターゲット名の変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="226"/>
        <source>Click a target to give it another id</source>
        <translation>クリックしたターゲットの ID を変更します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="228"/>
        <source>Scale bar</source>
        <translation>スケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="228"/>
        <source>Click the two end targets of a scale bar</source>
        <translation>スケールバーの両端のターゲットをクリックします</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="239"/>
        <source>Undo</source>
        <translation>元に戻す</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="241"/>
        <source>Undo (Ctrl+Z)</source>
        <translation>元に戻す (Ctrl+Z)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="242"/>
        <source>Redo</source>
        <translation>やり直し</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="244"/>
        <source>Redo (Ctrl+Shift+Z)</source>
        <translation>やり直し (Ctrl+Shift+Z)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="248"/>
        <source>Zoom in (+)</source>
        <translation>ズームイン (+)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="248"/>
        <source>Zoom out (-)</source>
        <translation>ズームアウト (-)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="248"/>
        <source>Whole photo</source>
        <translation>写真全体</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="248"/>
        <source>One photo pixel per screen pixel</source>
        <translation>写真の 1 画素を画面の 1 画素に</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="262"/>
        <source>Photo of the epoch (PageUp / PageDown)</source>
        <translation>計測回の写真 (PageUp / PageDown)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="270"/>
        <source>Residual vectors are drawn this many times longer</source>
        <translation>残差ベクトルをこの倍率で拡大して表示します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="273"/>
        <source>Snap</source>
        <translation>スナップ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="275"/>
        <source>A dragged target snaps to the centre of the target under it</source>
        <translation>ドラッグしたターゲットを下にあるターゲットの中心に合わせます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="278"/>
        <source>Photo:</source>
        <translation>写真:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="280"/>
        <source>Residuals:</source>
        <translation>残差:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="325"/>
        <source>coded</source>
        <translation>コード付き</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="325"/>
        <source>uncoded</source>
        <translation>コードなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="326"/>
        <source>clicked/edited</source>
        <translation>クリック/編集</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="326"/>
        <source>rejected</source>
        <translation>棄却</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="340"/>
        <source>No photo {} in epoch {}.</source>
        <translation>計測回 {1} に写真 {0} はありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="377"/>
        <source>Photo {} — epoch {}</source>
        <translation>写真 {} — 計測回 {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="384"/>
        <source>This photo has no file in the site.</source>
        <translation>この写真にはサイト内のファイルがありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="386"/>
        <source>Photo file not found: {}</source>
        <translation>写真ファイルが見つかりません: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="397"/>
        <source>Cannot read the photo (not a JPEG/TIFF/PNG image, or corrupt): {}</source>
        <translation>写真を読み込めません (JPEG/TIFF/PNG 画像でないか、破損しています): {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="441"/>
        <source>This is the last photo of the epoch.</source>
        <translation>計測回の最後の写真です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="441"/>
        <source>This is the first photo of the epoch.</source>
        <translation>計測回の最初の写真です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="460"/>
        <source>{} targets</source>
        <translation>ターゲット {} 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="462"/>
        <source>no adjustment run</source>
        <translation>調整計算なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="464"/>
        <source>run {}: {} rejected</source>
        <translation>計算 {}: 棄却 {} 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="494"/>
        <source>No rejected observation in this epoch&apos;s latest run.</source>
        <translation>この計測回の最新の計算に棄却された観測はありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="501"/>
        <source>Rejected: {} in photo {} (residual {:.2f} px)</source>
        <translation>棄却: 写真 {1} の {0} (残差 {2:.2f} px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="516"/>
        <source>Pan and zoom.</source>
        <translation>移動・ズーム。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="517"/>
        <source>Click near a target to measure it.</source>
        <translation>ターゲットの近くをクリックすると計測します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="518"/>
        <source>Drag a target to move it.</source>
        <translation>ターゲットをドラッグして移動します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="519"/>
        <source>Click a target to delete it.</source>
        <translation>削除するターゲットをクリックします。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="520"/>
        <source>Click a target to rename it.</source>
        <translation>名前を変更するターゲットをクリックします。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="521"/>
        <source>Click the first target of the scale bar.</source>
        <translation>スケールバーの 1 点目のターゲットをクリックします。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="538"/>
        <source>No target here.</source>
        <translation>ここにターゲットはありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="554"/>
        <source>Scale bar from {}: click its other end.</source>
        <translation>スケールバーの始点 {}: もう一方の端をクリックします。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="556"/>
        <source>Click another target for the other end.</source>
        <translation>もう一方の端には別のターゲットをクリックしてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="586"/>
        <source>Cannot measure in this photo: {}</source>
        <translation>この写真では計測できません: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="591"/>
        <source>No target found near column {:.1f}, row {:.1f}: nothing added.</source>
        <translation>列 {:.1f}、行 {:.1f} の近くにターゲットが見つかりません: 追加しませんでした。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="612"/>
        <source>Add target {}</source>
        <translation>ターゲット {} を追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="614"/>
        <source>Added {} at column {:.2f}, row {:.2f} (σ {:.3f} px).</source>
        <translation>{} を列 {:.2f}、行 {:.2f} に追加しました (σ {:.3f} px)。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="648"/>
        <source>Move target {}</source>
        <translation>ターゲット {} を移動</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="650"/>
        <source>Moved {} to column {:.2f}, row {:.2f}.</source>
        <translation>{} を列 {:.2f}、行 {:.2f} に移動しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="657"/>
        <source>Select a target first.</source>
        <translation>先にターゲットを選択してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="663"/>
        <source>Delete target {}</source>
        <translation>ターゲット {} を削除</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="665"/>
        <source>Deleted {}.</source>
        <translation>{} を削除しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="673"/>
        <source>Rename {} to {}</source>
        <translation>{} を {} に名前変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="683"/>
        <source>Scale bar {}–{}</source>
        <translation>スケールバー {}–{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="685"/>
        <source>Scale bar {}–{}: {:.5f} m ± {:.3f} mm.</source>
        <translation>スケールバー {}–{}: {:.5f} m ± {:.3f} mm。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="727"/>
        <source>Not done: {}</source>
        <translation>実行できません: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="737"/>
        <source>Last edit: {}</source>
        <translation>最後の編集: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="764"/>
        <source>col {:.1f}  row {:.1f}</source>
        <translation>列 {:.1f}  行 {:.1f}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="406"/>
        <source>Overviews of {}</source>
        <translation>{} のオーバービュー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="624"/>
        <source>{} is measured already here (column {:.2f}, row {:.2f}).</source>
        <translation>{} はここで計測済みです（列 {:.2f}、行 {:.2f}）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="629"/>
        <source>Re-measure {}</source>
        <translation>{} を再計測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="631"/>
        <source>{} measured again at column {:.2f}, row {:.2f} (σ {:.3f} px).</source>
        <translation>{} を列 {:.2f}、行 {:.2f} で再計測しました（σ {:.3f} px）。</translation>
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
        <location filename="../rockphoto_plugin/processing/pipeline_algorithm.py" line="125"/>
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
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="36"/>
        <source>Network pre-analysis (plan)</source>
        <translation>撮影計画の事前解析 (plan)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="39"/>
        <source>Photogrammetry</source>
        <translation>写真測量</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="45"/>
        <source>Predicts the precision of a planned camera network before going to the site: reads a design file (JSON) and writes the expected point precisions into the output folder.</source>
        <translation>現場に行く前に、計画した撮影配置の精度を予測します: 設計ファイル (JSON) を読み込み、予想される点の精度を出力フォルダに書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="52"/>
        <source>Design file (JSON)</source>
        <translation>設計ファイル (JSON)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="54"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/plan_algorithm.py" line="66"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
</context>
<context>
    <name>RenameDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="102"/>
        <source>Rename target</source>
        <translation>ターゲット名の変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="106"/>
        <source>Target id of {}:</source>
        <translation>{} のターゲット ID:</translation>
    </message>
</context>
<context>
    <name>ReportAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="54"/>
        <source>Client report (PDF)</source>
        <translation>報告書（PDF）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="57"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="66"/>
        <source>Writes the client report as one PDF built on a QGIS print layout: title block, summary in plain words, face and plan maps, precision and displacement tables, alerts with their actions, plots, method and quality, appendix.</source>
        <translation>QGIS の印刷レイアウトで作った報告書を1つの PDF に書き出します：表題欄、平易な要約、正面図と平面図、精度と変位の表、警報と対応、グラフ、方法と品質、付録。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="66"/>
        <source>Give a site GeoPackage (epochs: its epoch names, the reference first; empty: the first and the latest adjusted epoch), or adjust output folders with their compare output folder.</source>
        <translation>現場の GeoPackage（計測回：その計測回の名前、基準を先頭に。空欄なら最初と最新の調整計算済みの計測回）か、調整計算の出力フォルダとその比較出力フォルダを指定します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="66"/>
        <source>The PDF is written whole or not at all.</source>
        <translation>PDF は完全に書き出されるか、まったく書き出されないかのどちらかです。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="79"/>
        <source>Site (GeoPackage)</source>
        <translation>現場（GeoPackage）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="81"/>
        <source>Epochs: site epoch names or result folders, the reference first (one per line or separated by &apos;;&apos;)</source>
        <translation>計測回：現場の計測回の名前か結果フォルダ、基準を先頭に（1行に1つ、または ';' 区切り）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="85"/>
        <source>Compare output folder (with result folders)</source>
        <translation>比較出力フォルダ（結果フォルダと一緒に）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="88"/>
        <source>Total-station coordinates for the plan view (CSV)</source>
        <translation>平面図用のトータルステーション座標（CSV）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="91"/>
        <source>Total-station check points (CSV)</source>
        <translation>トータルステーションの検査点（CSV）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="94"/>
        <source>Coordinate reference system</source>
        <translation>座標参照系</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="96"/>
        <source>Language</source>
        <translation>言語</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="96"/>
        <source>Japanese</source>
        <translation>日本語</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="96"/>
        <source>English</source>
        <translation>英語</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="100"/>
        <source>Paper</source>
        <translation>用紙</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="100"/>
        <source>A4 portrait</source>
        <translation>A4 縦</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="100"/>
        <source>A3 landscape</source>
        <translation>A3 横</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="103"/>
        <source>Print-layout template of your own (.qpt)</source>
        <translation>独自の印刷レイアウトのテンプレート（.qpt）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="106"/>
        <source>Client</source>
        <translation>発注者</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="108"/>
        <source>Surveyor</source>
        <translation>計測者</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="110"/>
        <source>Report</source>
        <translation>報告書</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="112"/>
        <source>Pages</source>
        <translation>ページ数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="113"/>
        <source>Management level</source>
        <translation>管理レベル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="121"/>
        <source>Give a site or result folders</source>
        <translation>現場か結果フォルダを指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_algorithm.py" line="136"/>
        <source>Report written: {path} ({pages} pages)</source>
        <translation>報告書を書き出しました：{path}（{pages} ページ）</translation>
    </message>
</context>
<context>
    <name>ReportDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="25"/>
        <source>Client report</source>
        <translation>報告書</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="39"/>
        <source>Epochs (the first checked is the reference):</source>
        <translation>計測回（最初にチェックしたものが基準）：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="41"/>
        <source>Japanese</source>
        <translation>日本語</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="42"/>
        <source>English</source>
        <translation>英語</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="44"/>
        <source>Language:</source>
        <translation>言語：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="46"/>
        <source>A4 portrait</source>
        <translation>A4 縦</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="47"/>
        <source>A3 landscape</source>
        <translation>A3 横</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="48"/>
        <source>Paper:</source>
        <translation>用紙：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="50"/>
        <source>Print layout templates (*.qpt)</source>
        <translation>印刷レイアウトのテンプレート (*.qpt)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="53"/>
        <source>Template of your own (optional):</source>
        <translation>独自のテンプレート（任意）：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="55"/>
        <source>Client:</source>
        <translation>発注者：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="57"/>
        <source>Surveyor:</source>
        <translation>計測者：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="63"/>
        <source>PDF:</source>
        <translation>PDF：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="69"/>
        <source>Write PDF</source>
        <translation>PDF を書き出す</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="70"/>
        <source>Open as layout</source>
        <translation>レイアウトとして開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="89"/>
        <source>Check at least one epoch.</source>
        <translation>計測回を1つ以上チェックしてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="91"/>
        <source>Choose the PDF to write.</source>
        <translation>書き出す PDF を選んでください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="93"/>
        <source>The template file does not exist.</source>
        <translation>テンプレートのファイルがありません。</translation>
    </message>
</context>
<context>
    <name>ResidualPlotCanvas</name>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="117"/>
        <source>No residuals</source>
        <translation>残差なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="129"/>
        <source>rejected</source>
        <translation>棄却</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="133"/>
        <source>{} px</source>
        <translation>{} px</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="141"/>
        <source>column (px)</source>
        <translation>列 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="142"/>
        <source>row (px)</source>
        <translation>行 (px)</translation>
    </message>
</context>
<context>
    <name>ResultLayers</name>
    <message>
        <location filename="../rockphoto_plugin/gui/result_layers.py" line="22"/>
        <source>Targets of run {}</source>
        <translation>計算 {} のターゲット</translation>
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
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="232"/>
        <source>RockPhoto results</source>
        <translation>RockPhoto 調整結果</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="244"/>
        <source>Adjustment run of this epoch</source>
        <translation>この計測回の調整計算</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="249"/>
        <source>Refresh</source>
        <translation>更新</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>σ0</source>
        <translation>σ0</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>σX σY σZ</source>
        <translation>σX σY σZ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>σXYZ</source>
        <translation>σXYZ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>RMS of residuals</source>
        <translation>残差の RMS</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>Redundancy</source>
        <translation>冗長度</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>Iterations</source>
        <translation>反復回数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="265"/>
        <source>Datum</source>
        <translation>データム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="338"/>
        <source>Rejected</source>
        <translation>棄却</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="291"/>
        <source>Rejected observations</source>
        <translation>棄却された観測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="293"/>
        <source>w: normalised residual (data snooping); a rejected observation is left out of the adjustment.</source>
        <translation>w: 正規化残差 (データスヌーピング)。棄却された観測は調整から除外されます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="299"/>
        <source>Largest residuals (kept observations)</source>
        <translation>大きい残差 (採用された観測)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="303"/>
        <source>Double-click: show the target in its photo</source>
        <translation>ダブルクリック: 写真上でターゲットを表示</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="304"/>
        <source>Residuals</source>
        <translation>残差</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="378"/>
        <source>Photo</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="308"/>
        <source>Obs.</source>
        <translation>観測数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="308"/>
        <source>RMS (px)</source>
        <translation>RMS (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="308"/>
        <source>max |v| (px)</source>
        <translation>最大 |v| (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="313"/>
        <source>Double-click: open the photo</source>
        <translation>ダブルクリック: 写真を開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="316"/>
        <source>Residual vectors in the photo</source>
        <translation>写真上の残差ベクトル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="318"/>
        <source>Photos</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="331"/>
        <source>Camera</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="322"/>
        <source>Parameter</source>
        <translation>パラメータ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="322"/>
        <source>Value</source>
        <translation>値</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="322"/>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="322"/>
        <source>|value|/σ</source>
        <translation>|値|/σ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="322"/>
        <source>Unit</source>
        <translation>単位</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="325"/>
        <source>Parameters</source>
        <translation>パラメータ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="325"/>
        <source>Correlation</source>
        <translation>相関</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="577"/>
        <source>High correlations</source>
        <translation>高い相関</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="329"/>
        <source>Interior orientation</source>
        <translation>内部標定要素</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="335"/>
        <source>From</source>
        <translation>始点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="335"/>
        <source>To</source>
        <translation>終点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="335"/>
        <source>Length (m)</source>
        <translation>長さ (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="335"/>
        <source>Adjusted (m)</source>
        <translation>調整値 (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="335"/>
        <source>v</source>
        <translation>v</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="379"/>
        <source>w</source>
        <translation>w</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="338"/>
        <source>Control point</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="338"/>
        <source>dX</source>
        <translation>dX</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="338"/>
        <source>dY</source>
        <translation>dY</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="338"/>
        <source>dZ</source>
        <translation>dZ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="338"/>
        <source>Test</source>
        <translation>検定量</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="338"/>
        <source>Limit</source>
        <translation>限界値</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="611"/>
        <source>Scale bars</source>
        <translation>スケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="611"/>
        <source>Control points</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="345"/>
        <source>Checks</source>
        <translation>検査</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="375"/>
        <source>Warnings</source>
        <translation>警告</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="378"/>
        <source>Target</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="378"/>
        <source>v col (px)</source>
        <translation>v 列 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="379"/>
        <source>v row (px)</source>
        <translation>v 行 (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="379"/>
        <source>|v| (px)</source>
        <translation>|v| (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="441"/>
        <source>Epoch {}</source>
        <translation>計測回 {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="442"/>
        <source>No result to show: {}</source>
        <translation>表示する結果がありません: {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="446"/>
        <source>Epoch {0} — run {1}</source>
        <translation>計測回 {0} — 計算 {1}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="448"/>
        <source>Run {0} · {1}</source>
        <translation>計算 {0} · {1}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="467"/>
        <source>{0}  ({1} px)</source>
        <translation>{0}  ({1} px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="467"/>
        <source>A posteriori standard deviation of unit weight; about 1 when the a-priori image sigma was right</source>
        <translation>単位重みの事後標準偏差。事前の画像σが適切なら約 1</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="476"/>
        <source>Mean standard deviations of the target coordinates</source>
        <translation>ターゲット座標の標準偏差の平均</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="482"/>
        <source>{} px</source>
        <translation>{} px</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="488"/>
        <source>{}, converged</source>
        <translation>{}、収束</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="488"/>
        <source>{}, NOT converged</source>
        <translation>{}、収束せず</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="494"/>
        <source>{0}, defined by {1} targets</source>
        <translation>{0}、{1} 点のターゲットで定義</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="498"/>
        <source>{} observation(s)</source>
        <translation>{} 観測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="499"/>
        <source>Warnings ({})</source>
        <translation>警告 ({})</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="534"/>
        <source>Rejected observations ({})</source>
        <translation>棄却された観測 ({})</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="534"/>
        <source>Rejected observations: none</source>
        <translation>棄却された観測: なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="563"/>
        <source>fixed</source>
        <translation>固定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="567"/>
        <source>Not significant: |value| &lt; 3 σ</source>
        <translation>有意でない: |値| &lt; 3σ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="577"/>
        <source>High correlations: none</source>
        <translation>高い相関: なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="605"/>
        <source>yes</source>
        <translation>はい</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="605"/>
        <source>no</source>
        <translation>いいえ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="611"/>
        <source>Scale bars: none in this run</source>
        <translation>スケールバー: この計算にはなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="611"/>
        <source>Control points: none in this run</source>
        <translation>基準点: この計算にはなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="689"/>
        <source>No warnings.</source>
        <translation>警告はありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="709"/>
        <source>{0}: RMS {1} px</source>
        <translation>{0}: RMS {1} px</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="471"/>
        <source>(scale arbitrary)</source>
        <translation>（縮尺は任意）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="472"/>
        <source>No scale bar or control point: the network has no metric scale, its lengths are in an arbitrary unit.</source>
        <translation>スケールバーも基準点もありません：このネットワークには実寸の縮尺がなく、長さの単位は任意です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="359"/>
        <source>Lens model and precision checks</source>
        <translation>レンズモデルと精度の検査</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="368"/>
        <source>Residual pattern per camera</source>
        <translation>カメラごとの残差パターン</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="370"/>
        <source>Lens</source>
        <translation>レンズ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="641"/>
        <source>none</source>
        <translation>なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="627"/>
        <source>Lens model &apos;{0}&apos;: added parameter groups kept: {1}.</source>
        <translation>レンズモデル '{0}'：採用した追加パラメータのグループ：{1}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="630"/>
        <source>significant</source>
        <translation>有意</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="631"/>
        <source>not significant</source>
        <translation>有意でない</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="632"/>
        <source>too correlated</source>
        <translation>相関が高すぎる</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="634"/>
        <source>  {0}: {1} (F = {2}, p = {3}, largest correlation {4})</source>
        <translation>  {0}：{1}（F = {2}、p = {3}、最大の相関 {4}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="641"/>
        <source>Estimated: {0}</source>
        <translation>推定した要素：{0}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="644"/>
        <source>Camera {0}: a systematic pattern of {1} px remains in {2} image cell(s).</source>
        <translation>カメラ {0}：{2} 個の画像セルに {1} px の系統的なパターンが残っています。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="648"/>
        <source>Camera {0}: no systematic residual pattern.</source>
        <translation>カメラ {0}：系統的な残差パターンはありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="652"/>
        <source>  residuals of neighbouring targets: correlation {0}</source>
        <translation>  隣接ターゲットの残差の相関：{0}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="656"/>
        <source>External precision check (split by {0}): the two independent parts agree on {1} targets to {2} times their stated σ (X {3}, Y {4}, Z {5}). About 1: the stated precision holds; above it, the stated σ is optimistic by about that factor.</source>
        <translation>外部精度の検査（{0} で分割）：独立な二つの部分は {1} 個のターゲットで示された σ の {2} 倍で一致しました（X {3}、Y {4}、Z {5}）。約 1 なら示された精度は妥当で、それより大きければ示された σ はほぼその倍率だけ楽観的です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="664"/>
        <source>No split check in this run (adjust with --split-check camera, series or station to measure the external precision).</source>
        <translation>この計算には分割検査がありません（外部精度を測るには --split-check camera、series または station で調整してください）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/results_panel.py" line="486"/>
        <source>not recorded (imported run)</source>
        <translation>記録なし（取り込んだ計算）</translation>
    </message>
</context>
<context>
    <name>RockPhotoDock</name>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="245"/>
        <source>RockPhoto site</source>
        <translation>RockPhoto 現場</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="284"/>
        <source>New site…</source>
        <translation>新しい現場…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="287"/>
        <source>Open site…</source>
        <translation>現場を開く…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="291"/>
        <source>RockPhoto settings…</source>
        <translation>RockPhoto の設定…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="329"/>
        <source>Epochs</source>
        <translation>計測回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="330"/>
        <source>Add epoch…</source>
        <translation>計測回を追加…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="332"/>
        <source>Edit epoch…</source>
        <translation>計測回を編集…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="346"/>
        <source>Photos</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="347"/>
        <source>Control points</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="348"/>
        <source>Scale bars</source>
        <translation>スケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="373"/>
        <source>Detect targets</source>
        <translation>ターゲット検出</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="374"/>
        <source>Find the targets in the epoch&apos;s photos (clicked and edited targets are kept)</source>
        <translation>計測回の写真からターゲットを検出します（クリック・編集したターゲットは残ります）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="377"/>
        <source>Adjust</source>
        <translation>調整計算</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="378"/>
        <source>Bundle adjustment of the epoch (kept as a new run)</source>
        <translation>計測回のバンドル調整計算（新しい計算結果として保存）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="424"/>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="440"/>
        <source>Add photos…</source>
        <translation>写真を追加…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="442"/>
        <source>Cameras…</source>
        <translation>カメラ…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="449"/>
        <source>Photo</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="449"/>
        <source>Name</source>
        <translation>名前</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="450"/>
        <source>Camera</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="450"/>
        <source>Size (px)</source>
        <translation>サイズ (px)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1147"/>
        <source>Focal length</source>
        <translation>焦点距離</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="449"/>
        <source>Targets</source>
        <translation>ターゲット数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="449"/>
        <source>Status</source>
        <translation>状態</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="467"/>
        <source>Drop photo files here to add them to the epoch</source>
        <translation>写真ファイルをここにドロップすると計測回に追加されます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="500"/>
        <source>Add row</source>
        <translation>行を追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="502"/>
        <source>Delete rows</source>
        <translation>行を削除</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="523"/>
        <source>Import CSV…</source>
        <translation>CSV を読み込む…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="514"/>
        <source>Target</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="517"/>
        <source>A sigma of 0 holds that coordinate fixed</source>
        <translation>σ = 0 の座標は固定されます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="525"/>
        <source>Import bar library…</source>
        <translation>スケールバー台帳を読み込む…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="527"/>
        <source>Bar</source>
        <translation>スケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="527"/>
        <source>From</source>
        <translation>始点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="527"/>
        <source>To</source>
        <translation>終点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="527"/>
        <source>Length (m)</source>
        <translation>長さ (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="527"/>
        <source>σ (mm)</source>
        <translation>σ (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="557"/>
        <source>local (face view)</source>
        <translation>ローカル（正面図）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="602"/>
        <source>New site</source>
        <translation>新しい現場</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="632"/>
        <source>Site GeoPackage (*.gpkg)</source>
        <translation>現場 GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="620"/>
        <source>Site created: {}</source>
        <translation>現場を作成しました：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="632"/>
        <source>Open site</source>
        <translation>現場を開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="644"/>
        <source>Site opened: {}</source>
        <translation>現場を開きました：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="998"/>
        <source>file missing</source>
        <translation>ファイルなし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1000"/>
        <source>not measured</source>
        <translation>未計測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1002"/>
        <source>too few targets</source>
        <translation>ターゲット不足</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1004"/>
        <source>measured</source>
        <translation>計測済み</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1013"/>
        <source>Double-click to choose another camera</source>
        <translation>ダブルクリックでカメラを変更</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1069"/>
        <source>Photos ({})</source>
        <translation>写真 ({})</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1070"/>
        <source>Add photos to the epoch</source>
        <translation>計測回に写真を追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1082"/>
        <source>Adding photos</source>
        <translation>写真の追加</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1125"/>
        <source>{n} photo(s) added.</source>
        <translation>写真を {n} 枚追加しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1130"/>
        <source>New camera(s) from EXIF: {}. Check them in Cameras….</source>
        <translation>EXIF から新しいカメラ：{}。「カメラ…」で確認してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1135"/>
        <source>Left out:</source>
        <translation>追加されなかったもの：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1231"/>
        <source>row {}, {}: &apos;{}&apos; is not a number</source>
        <translation>{} 行目、{}：「{}」は数値ではありません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1274"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV ファイル (*.csv)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1290"/>
        <source>Import control points</source>
        <translation>基準点を読み込む</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1290"/>
        <source>{n} control point(s) imported.</source>
        <translation>基準点を {n} 点読み込みました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1294"/>
        <source>Import scale bars</source>
        <translation>スケールバーを読み込む</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1294"/>
        <source>{n} scale bar(s) added.</source>
        <translation>スケールバーを {n} 本追加しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1298"/>
        <source>Import a scale-bar library</source>
        <translation>スケールバー台帳を読み込む</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1298"/>
        <source>{n} scale bar(s) added from the library.</source>
        <translation>台帳からスケールバーを {n} 本追加しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1306"/>
        <source>Another job is running; wait for it or cancel it.</source>
        <translation>別の処理が実行中です。終わるまで待つか、キャンセルしてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1319"/>
        <source>{} cancelled: nothing was written.</source>
        <translation>{}をキャンセルしました。何も書き込まれていません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1322"/>
        <source>{} failed: {}</source>
        <translation>{}に失敗しました：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1375"/>
        <source>Detecting targets</source>
        <translation>ターゲット検出</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1379"/>
        <source>{total} target(s) detected in {n} photo(s).</source>
        <translation>写真 {n} 枚でターゲットを {total} 個検出しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1383"/>
        <source>{} clicked or edited target(s) kept.</source>
        <translation>クリック・編集したターゲット {} 個はそのまま残しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1395"/>
        <source>Adjusting</source>
        <translation>調整計算</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="849"/>
        <source>, not converged</source>
        <translation>、収束せず</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1406"/>
        <source>Adjustment kept as run {}.</source>
        <translation>調整計算の結果を計算 {} として保存しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1358"/>
        <source>writing to the site</source>
        <translation>現場ファイルに書き込み中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="319"/>
        <source>Measure and edit the targets of the selected photo</source>
        <translation>選択した写真のターゲットを計測・編集します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="562"/>
        <source>Site: {name}   CRS: {crs}
File: {file}</source>
        <translation>現場：{name}   座標系：{crs}
ファイル：{file}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="318"/>
        <source>Photo view…</source>
        <translation>写真ビュー…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="380"/>
        <source>Compare…</source>
        <translation>比較…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1500"/>
        <source>Comparing</source>
        <translation>比較中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1512"/>
        <source>Management level {0}: {1} target(s) moved significantly{2}</source>
        <translation>管理レベル {0}：有意に変位したターゲット {1} 点{2}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="933"/>
        <source>Photo thumbnails</source>
        <translation>写真のサムネイル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="381"/>
        <source>Displacements, strain and management levels between epochs (latest runs), as map layers</source>
        <translation>計測回間の変位・ひずみ・管理レベル（最新の調整計算どうし）を地図レイヤとして表示</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="388"/>
        <source>Time series on the map</source>
        <translation>地図上で経時変化を見る</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="391"/>
        <source>Click a target or a strain triangle of the monitoring layers to see it over the epochs</source>
        <translation>計測レイヤのターゲットやひずみ三角形をクリックすると計測回ごとの変化を表示します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1474"/>
        <source>Comparing needs two adjusted epochs: adjust the epochs first.</source>
        <translation>比較には調整計算済みの計測回が2つ必要です。先に計測回の調整計算をしてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1518"/>
        <source>Georeferenced: residual RMS {:.1f} mm.</source>
        <translation>座標変換済み: 残差 RMS {:.1f} mm。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1606"/>
        <source>Click a target, an arrow or a strain triangle of the RockPhoto layers.</source>
        <translation>RockPhoto レイヤのターゲット、矢印またはひずみ三角形をクリックしてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1618"/>
        <source>Target {} has no displacement in the site&apos;s layers.</source>
        <translation>ターゲット {} の変位は現場のレイヤにありません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="394"/>
        <source>Name targets</source>
        <translation>ターゲット名の引継ぎ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="395"/>
        <source>Give the epoch&apos;s uncoded targets the names they have in the reference epoch (done after each adjustment of a later epoch)</source>
        <translation>この計測回のコードなしターゲットに基準計測回での名前を付けます（後続計測回の調整計算のたびに自動で行います）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1432"/>
        <source>Naming targets</source>
        <translation>ターゲット名の引継ぎ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1436"/>
        <source>Targets of {e} named after {r}: {m} carried over, {n} new ({new}); alignment RMS {rms:.1f} mm.</source>
        <translation>{e} のターゲットに {r} の名前を付けました: 引継ぎ {m} 個、新規 {n} 個（{new}）、位置合わせ RMS {rms:.1f} mm。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="384"/>
        <source>Report…</source>
        <translation>報告書…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="385"/>
        <source>The client report of the site (PDF, or a print layout to edit)</source>
        <translation>現場の報告書（PDF、または編集できる印刷レイアウト）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="836"/>
        <source>Runs</source>
        <translation>計算</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="399"/>
        <source>Face view</source>
        <translation>正面図</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="401"/>
        <source>The compared epochs on the face (X along the face, Y up the dip) in a window of their own</source>
        <translation>比較した計測回を正面図（X は法面に沿って水平、Y は傾斜の上向き）として別ウィンドウに表示</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="404"/>
        <source>TS check…</source>
        <translation>TS 検証…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="406"/>
        <source>The total-station check points of the last comparison (ΔE ΔN ΔH, RMS, outliers)</source>
        <translation>直前の比較のトータルステーション検証点（ΔE ΔN ΔH、RMS、外れ値）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="478"/>
        <source>Results…</source>
        <translation>結果…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="479"/>
        <source>Open the selected run in the results panel</source>
        <translation>選んだ計算を結果パネルで開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="836"/>
        <source>Runs ({})</source>
        <translation>計算（{}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="860"/>
        <source>(scale arbitrary: no scale bar or control point)</source>
        <translation>（縮尺は任意：スケールバーも基準点もありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1095"/>
        <source>Date of the epoch</source>
        <translation>計測日</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1095"/>
        <source>The photos were taken on {taken} (EXIF). Use this as the date of epoch &apos;{epoch}&apos;?</source>
        <translation>写真の撮影日時は {taken} です（EXIF）。計測回 '{epoch}' の計測日にしますか？</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1127"/>
        <source>{n} photo(s) added, {k} left out.</source>
        <translation>{n} 枚の写真を追加し、{k} 件を除外しました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1147"/>
        <source>Focal length of the lens for the {n} photo(s) without one in their EXIF (mm):</source>
        <translation>EXIF に焦点距離がない写真 {n} 枚のレンズの焦点距離（mm）：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1451"/>
        <source>… and {n} more</source>
        <translation>… ほか {n} 点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1516"/>
        <source>Moved significantly: {}</source>
        <translation>有意に変位したターゲット：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1525"/>
        <source>Total-station check: {n} point(s), RMS {rms} mm (3D), {k} outlier(s) — see TS check….</source>
        <translation>トータルステーション検証：{n} 点、RMS {rms} mm（3次元）、外れ値 {k} 点 — 「TS 検証…」を参照。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="851"/>
        <source>{it} iterations{conv}</source>
        <translation>反復 {it} 回{conv}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="853"/>
        <source>imported run: iterations not recorded</source>
        <translation>取り込んだ計算：反復回数の記録なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="854"/>
        <source>Run {run}: σ0 = {s0} ({steps}); σX = {sx}, σY = {sy}, σZ = {sz}</source>
        <translation>計算 {run}：σ0 = {s0}（{steps}）；σX = {sx}、σY = {sy}、σZ = {sz}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="858"/>
        <source>(the run does not give its targets' σ)</source>
        <translation>（この計算にはターゲットの σ がありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="294"/>
        <source>Site</source>
        <translation>現場</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="295"/>
        <source>Copy the site, see where it is kept and set its photo folder</source>
        <translation>現場のコピー、保存場所の確認、写真フォルダーの設定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="300"/>
        <source>Copy site to…</source>
        <translation>現場をコピー…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="302"/>
        <source>Site properties…</source>
        <translation>現場のプロパティ…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="553"/>
        <source>No site open: create one or open a site file (.gpkg) or a site in a PostgreSQL database.</source>
        <translation>現場が開かれていません。新しく作るか、現場ファイル（.gpkg）または PostgreSQL データベースの現場を開いてください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="559"/>
        <source>Site: {name}   CRS: {crs}
Database: {where}</source>
        <translation>現場：{name}   座標系：{crs}
データベース：{where}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="565"/>
        <source>Read-only: this database role may read the site but not change it.</source>
        <translation>読み取り専用：このデータベースロールは現場を読めますが変更できません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="565"/>
        <source>Read-only: the site file cannot be written.</source>
        <translation>読み取り専用：現場ファイルに書き込めません。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="646"/>
        <source>(read-only)</source>
        <translation>（読み取り専用）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="665"/>
        <source>Copying a site into a database needs a PostgreSQL connection saved in QGIS (Browser › PostgreSQL › New Connection…).</source>
        <translation>現場をデータベースにコピーするには、QGIS に保存した PostgreSQL の接続が必要です（ブラウザ › PostgreSQL › 新しい接続…）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="685"/>
        <source>Copying the site</source>
        <translation>現場をコピー中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="689"/>
        <source>Site copied to {where}: {n} rows ({epochs} epoch(s), {photos} photo(s), {runs} run(s)).</source>
        <translation>現場を {where} にコピーしました：{n} 行（計測回 {epochs}、写真 {photos}、計算 {runs}）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="699"/>
        <source>Copy site to</source>
        <translation>現場をコピー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="699"/>
        <source>The site was copied to {}. Open the copy now?</source>
        <translation>現場を {} にコピーしました。コピーを開きますか？</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1034"/>
        <source>(none)</source>
        <translation>（なし）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1035"/>
        <source>this computer&apos;s photo folder for the site</source>
        <translation>この現場のこのコンピューターでの写真フォルダー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1036"/>
        <source>the site&apos;s photo root</source>
        <translation>現場の写真ルート</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/dock.py" line="1038"/>
        <source>Photo {photo} not found at {path} ({n} photo(s) of the epoch missing); photos are looked for under {root} ({origin}): set the folder in Site › Site properties….</source>
        <translation>写真 {photo} が {path} にありません（この計測回で見つからない写真 {n} 枚）。写真は {root}（{origin}）の下で探しています。現場 › 現場のプロパティ… でフォルダーを設定してください。</translation>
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
        <location filename="../rockphoto_plugin/plugin.py" line="60"/>
        <source>RockPhoto</source>
        <translation>RockPhoto</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="79"/>
        <source>Network pre-analysis…</source>
        <translation>撮影計画の事前解析…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="81"/>
        <source>Predict the precision of a planned camera network</source>
        <translation>計画した撮影配置の精度を予測します</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="58"/>
        <source>Roc&amp;kPhoto</source>
        <translation>RockPhoto(&amp;K)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="63"/>
        <source>Site dock</source>
        <translation>現場ドック</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="66"/>
        <source>Show or hide the RockPhoto site dock (epochs, photos, targets, adjustment)</source>
        <translation>RockPhoto 現場ドック（計測回・写真・ターゲット・調整計算）の表示／非表示</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="83"/>
        <source>Settings…</source>
        <translation>設定…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="72"/>
        <source>Adjust from CSV files…</source>
        <translation>CSV ファイルから調整計算…</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/plugin.py" line="75"/>
        <source>Bundle adjustment of a project given as CSV files (cameras, images, observations), in a Processing form; the site dock&apos;s Adjust works on the open site</source>
        <translation>CSV ファイル（カメラ・画像・観測）で与えたプロジェクトのバンドル調整（プロセシングのフォーム）。現場ドックの「調整計算」は開いている現場を計算します</translation>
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
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="15"/>
        <source>σ0 {0:.3f} ({1:.4f} px), RMS {2:.4f} px, {3} iterations</source>
        <translation>σ0 {0:.3f}（{1:.4f} 画素）、残差 RMS {2:.4f} 画素、反復 {3} 回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="20"/>
        <source>(not converged)</source>
        <translation>（収束せず）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="27"/>
        <source>Internal precision σX {0}  σY {1}  σZ {2}  σXYZ {3} {4}</source>
        <translation>内部精度 σX {0}  σY {1}  σZ {2}  σXYZ {3} {4}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="26"/>
        <source>(scale arbitrary: no scale bar or control)</source>
        <translation>（縮尺は任意：スケールバーも基準点もありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="31"/>
        <source>Datum {0}; redundancy {1}; {2} observations</source>
        <translation>データム {0}、冗長度 {1}、観測数 {2}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="34"/>
        <source>{0} well-determined targets define the datum</source>
        <translation>精度の良いターゲット {0} 点でデータムを定義</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/report_lines.py" line="38"/>
        <source>Rejected: photo {0}, target {1} (w = {2:.1f})</source>
        <translation>棄却：写真 {0}、ターゲット {1}（w = {2:.1f}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="67"/>
        <source>Rock slope monitoring report</source>
        <translation>岩盤斜面計測報告書</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/layout.py" line="420"/>
        <source>epoch</source>
        <translation>計測回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="74"/>
        <source>threshold {value} mm</source>
        <translation>しきい値 {value} mm</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="77"/>
        <source>displacement (mm)</source>
        <translation>変位 (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="78"/>
        <source>date</source>
        <translation>日付</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="79"/>
        <source>Displacement of the moved targets (bars: ±2σ)</source>
        <translation>有意に変位したターゲットの変位（棒：±2σ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="103"/>
        <source>forecast</source>
        <translation>予測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="106"/>
        <source>forecast interval</source>
        <translation>予測区間</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="109"/>
        <source>inverse velocity (day/mm)</source>
        <translation>逆速度（日/mm）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="110"/>
        <source>Inverse velocity</source>
        <translation>逆速度</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="157"/>
        <source>along the face (m)</source>
        <translation>法面に沿って水平（m）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="158"/>
        <source>up the face (m)</source>
        <translation>傾斜方向の上向き（m）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/plots.py" line="159"/>
        <source>Displacement vectors, face view (red: significant)</source>
        <translation>変位ベクトル（正面図、赤：有意）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="19"/>
        <source>free network, inner constraints on the datum targets</source>
        <translation>自由網、データムのターゲットに内部拘束</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="21"/>
        <source>free network, inner constraints on all targets</source>
        <translation>自由網、全ターゲットに内部拘束</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="40"/>
        <source>control points</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="30"/>
        <source> ({n} targets)</source>
        <translation>（ターゲット {n} 点）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="37"/>
        <source>{n} scale bar(s)</source>
        <translation>スケールバー {n} 本</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="42"/>
        <source>defined</source>
        <translation>あり</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="76"/>
        <source>Site</source>
        <translation>現場</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="77"/>
        <source>Client</source>
        <translation>発注者</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="78"/>
        <source>Surveyor / operator</source>
        <translation>計測者</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="79"/>
        <source>Epochs</source>
        <translation>計測回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="80"/>
        <source>Weather</source>
        <translation>天候</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="81"/>
        <source>Camera(s) and lens</source>
        <translation>カメラとレンズ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="83"/>
        <source>Software</source>
        <translation>ソフトウェア</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="84"/>
        <source>Coordinate reference system</source>
        <translation>座標参照系</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="84"/>
        <source>face view only (not georeferenced)</source>
        <translation>正面図のみ（座標変換なし）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="87"/>
        <source>Date of issue</source>
        <translation>発行日</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="90"/>
        <source>Prepared</source>
        <translation>作成</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="90"/>
        <source>Checked</source>
        <translation>照査</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="96"/>
        <source>Summary</source>
        <translation>要約</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="129"/>
        <source>One epoch only: this report gives its precision; displacements need a second epoch.</source>
        <translation>計測回は1回のみです：この報告書はその精度を示します。変位には2回目の計測回が必要です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="133"/>
        <source>Epoch {epoch}: {targets} targets, σ0 = {s0}.</source>
        <translation>計測回 {epoch}：ターゲット {targets} 点、σ0 = {s0}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="139"/>
        <source>Management level of the latest epoch ({epoch}): {level}.</source>
        <translation>最新の計測回（{epoch}）の管理レベル：{level}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="144"/>
        <source>What it asks for: {action}</source>
        <translation>対応：{action}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="148"/>
        <source>{n} of {m} targets moved significantly: {targets}.</source>
        <translation>ターゲット {m} 点のうち {n} 点が有意に変位しました：{targets}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="152"/>
        <source>No target moved significantly ({m} targets tested).</source>
        <translation>有意に変位したターゲットはありません（{m} 点を検定）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="157"/>
        <source>Largest displacement: {target}, {d} (σ {sigma}).</source>
        <translation>最大の変位：{target}、{d}（σ {sigma}）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="164"/>
        <source>Failure-time forecast (inverse velocity, target {target}): {date} (interval {lower} – {upper}).</source>
        <translation>崩壊時刻予測（逆速度法、ターゲット {target}）：{date}（区間 {lower} ～ {upper}）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="170"/>
        <source>No failure-time forecast: the inverse velocity needs at least six epochs and a decreasing trend.</source>
        <translation>崩壊時刻予測はありません：逆速度法には6回以上の計測回と減少傾向が必要です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="175"/>
        <source>What the survey can detect: with the {test} test at α = {alpha} ({familywise} over the targets), displacements smaller than the minimal detectable displacement (MDD, {low} – {high}, median {median}) cannot be told from measurement noise: a target that did not move significantly may still have moved by up to its MDD.</source>
        <translation>この計測で検出できる範囲：{test} 検定（α = {alpha}、ターゲット全体に {familywise} の多重検定補正）では、最小検出変位（MDD、{low} ～ {high}、中央値 {median}）より小さい変位は計測誤差と区別できません。有意に変位していないターゲットも、その MDD までは動いている可能性があります。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="185"/>
        <source>The survey cannot support these alarm rules for some targets (their thresholds are below its MDD): {rules}.</source>
        <translation>この計測では一部のターゲットについて次の警報規則を裏付けられません（しきい値が MDD より小さい）：{rules}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="196"/>
        <source>Map: face view</source>
        <translation>図：正面図</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="196"/>
        <source>Map: plan view</source>
        <translation>図：平面図</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="202"/>
        <source>Displacement (arrows ×{factor})</source>
        <translation>変位（矢印 ×{factor}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="204"/>
        <source>Area strain of the triangles</source>
        <translation>三角形の面積ひずみ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="253"/>
        <source>Targets</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="214"/>
        <source>Face view (m; arrows ×{factor})</source>
        <translation>正面図（m、矢印 ×{factor}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="221"/>
        <source>Total-station points</source>
        <translation>トータルステーション点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="223"/>
        <source>Camera stations</source>
        <translation>カメラ位置</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="230"/>
        <source>Plan view, {crs} (arrows ×{factor})</source>
        <translation>平面図、{crs}（矢印 ×{factor}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="244"/>
        <source>Tables</source>
        <translation>表</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="245"/>
        <source>Precision of each epoch (cf. seed Table 5.2.1)</source>
        <translation>各計測回の精度（報告書 表5.2.1 参照）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="253"/>
        <source>Epoch</source>
        <translation>計測回</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="253"/>
        <source>Date</source>
        <translation>計測日</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="253"/>
        <source>Photos</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="253"/>
        <source>Image error</source>
        <translation>画像誤差</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="253"/>
        <source>Datum</source>
        <translation>データム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="253"/>
        <source>Scale</source>
        <translation>縮尺</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="267"/>
        <source>Check against the total station (cf. seed Table 5.2.2)</source>
        <translation>トータルステーションとの比較（報告書 表5.2.2 参照）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="271"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="460"/>
        <source>Target</source>
        <translation>ターゲット</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="273"/>
        <source>Distance (mm)</source>
        <translation>距離（mm）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="273"/>
        <source>Outlier</source>
        <translation>外れ値</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="278"/>
        <source>Displacements {reference} → {epoch} (moved targets first)</source>
        <translation>変位 {reference} → {epoch}（有意に変位したターゲットを先頭に）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="281"/>
        <source>significant</source>
        <translation>有意</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="282"/>
        <source>not significant</source>
        <translation>有意でない</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="286"/>
        <source>Test value / critical</source>
        <translation>検定量 / 棄却限界</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="286"/>
        <source>Test</source>
        <translation>検定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="295"/>
        <source>Level</source>
        <translation>レベル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="291"/>
        <source>Alerts (seed Tables 5.1.1 and 5.1.2)</source>
        <translation>警報（報告書 表5.1.1・表5.1.2）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="295"/>
        <source>Rule</source>
        <translation>規則</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="295"/>
        <source>Action</source>
        <translation>対応</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="302"/>
        <source>No alarm rule fired: level I for every target.</source>
        <translation>警報規則は発動していません：全ターゲットがレベル I です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="311"/>
        <source>Plots</source>
        <translation>グラフ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="356"/>
        <source>Method and quality</source>
        <translation>方法と品質</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="357"/>
        <source>Each epoch was adjusted as a self-calibrating bundle adjustment of its photos (collinearity equations, seed ch. 3); blunders were rejected by data snooping. Epochs are compared after a transformation onto the reference epoch&apos;s stable targets (seed 5.3), each displacement tested against its own covariance.</source>
        <translation>各計測回の写真はセルフキャリブレーション付きバンドル調整（共線条件式、報告書 第3章）で調整計算し、過誤はデータスヌーピングで棄却しました。計測回どうしは基準計測回の不動ターゲットへの座標変換（報告書 5.3）の後に比較し、各変位をその共分散で検定しています。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="364"/>
        <source>Epoch {epoch} ({date})</source>
        <translation>計測回 {epoch}（{date}）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="366"/>
        <source>{photos} photos, {targets} targets, {observations} image observations, redundancy {redundancy}.</source>
        <translation>写真 {photos} 枚、ターゲット {targets} 点、画像観測 {observations}、冗長度 {redundancy}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="371"/>
        <source>Datum: {datum}; scale: {scale}.</source>
        <translation>データム：{datum}、縮尺：{scale}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="373"/>
        <source>Self-calibration parameters: {params}.</source>
        <translation>セルフキャリブレーションのパラメータ：{params}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="373"/>
        <source>none (interior orientation held fixed)</source>
        <translation>なし（内部標定要素は固定）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="377"/>
        <source>σ0 = {s0} (image error {px}); rejected observations: {rejected}.</source>
        <translation>σ0 = {s0}（画像誤差 {px}）、棄却された観測：{rejected}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="383"/>
        <source>{iterations} iterations, converged: {converged}.</source>
        <translation>反復 {iterations} 回、収束：{converged}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="408"/>
        <source>Scale bar from</source>
        <translation>スケールバー 始点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="408"/>
        <source>to</source>
        <translation>終点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="408"/>
        <source>Length (m)</source>
        <translation>長さ (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="408"/>
        <source>Adjusted (m)</source>
        <translation>調整値 (m)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="417"/>
        <source>Control point</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="417"/>
        <source>Difference (mm)</source>
        <translation>差（mm）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="421"/>
        <source>Warnings of the run:</source>
        <translation>調整計算の警告：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="426"/>
        <source>Georeferencing</source>
        <translation>座標変換</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="427"/>
        <source>3D similarity onto {n} total-station targets ({targets}), residual RMS {rms}; heights as given (no geoid model).</source>
        <translation>トータルステーションのターゲット {n} 点（{targets}）への3次元相似変換、残差 RMS {rms}。高さは与えられたまま（ジオイドモデルなし）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="433"/>
        <source>Warnings of the comparison</source>
        <translation>比較の警告</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="443"/>
        <source>Appendix</source>
        <translation>付録</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="447"/>
        <source>RMS of the residuals per photo, {epoch}</source>
        <translation>写真ごとの残差の RMS、{epoch}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="460"/>
        <source>Photo</source>
        <translation>写真</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="450"/>
        <source>Observations</source>
        <translation>観測</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="450"/>
        <source>Rejected</source>
        <translation>棄却</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="457"/>
        <source>Rejected observations, {epoch}</source>
        <translation>棄却された観測、{epoch}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="465"/>
        <source>Camera parameters with σ, {epoch}</source>
        <translation>カメラのパラメータと σ、{epoch}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="468"/>
        <source>fixed</source>
        <translation>固定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="469"/>
        <source>Camera</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="469"/>
        <source>Parameter</source>
        <translation>パラメータ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="469"/>
        <source>Value</source>
        <translation>値</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="469"/>
        <source>Unit</source>
        <translation>単位</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/texts.py" line="112"/>
        <source>yes</source>
        <translation>はい</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/texts.py" line="113"/>
        <source>no</source>
        <translation>いいえ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="387"/>
        <source>Lens model &apos;{model}&apos;: added parameter groups kept (significant in the data): {kept}.</source>
        <translation>レンズモデル '{model}'：採用した追加パラメータのグループ（データで有意）：{kept}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="387"/>
        <source>none</source>
        <translation>なし</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="395"/>
        <source>External precision check: two independent photo sets (split by {key}) adjusted alone agree on {n} targets to {ratio} times their stated σ; about 1 means the stated precision holds, above it the stated σ is optimistic by about that factor.</source>
        <translation>外部精度の検査：独立な二つの写真の組（{key} で分割）を別々に調整すると、{n} 個のターゲットで示された σ の {ratio} 倍で一致しました。約 1 なら示された精度は妥当で、それより大きければ示された σ はほぼその倍率だけ楽観的です。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="43"/>
        <source>scale arbitrary (no scale bar or control point)</source>
        <translation>縮尺は任意（スケールバーも基準点もありません）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="115"/>
        <source>Scale arbitrary: epoch {epoch} had no scale bar and no control point, so its lengths and σ are in the network's own arbitrary unit, not in mm, and no displacement in mm can be derived from it. Measure a scale bar or control points and adjust again.</source>
        <translation>縮尺は任意：計測回 {epoch} にはスケールバーも基準点もなかったため、長さと σ は網の任意の単位で mm ではなく、この計測回から mm の変位は求められません。スケールバーか基準点を計測して調整計算をやり直してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/report/sections.py" line="263"/>
        <source>σX σY σZ of an epoch without scale (scale arbitrary) are in its network's own unit, not in mm.</source>
        <translation>縮尺のない計測回（縮尺は任意）の σX σY σZ は網の任意の単位で、mm ではありません。</translation>
    </message>
</context>
<context>
    <name>RunList</name>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="16"/>
        <source>inner (datum targets)</source>
        <translation>内部（基準ターゲット）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="17"/>
        <source>inner (all targets)</source>
        <translation>内部（全ターゲット）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="18"/>
        <source>control points</source>
        <translation>基準点</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="30"/>
        <source>Run</source>
        <translation>計算</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="30"/>
        <source>Time</source>
        <translation>日時</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="30"/>
        <source>σ0</source>
        <translation>σ0</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="30"/>
        <source>Datum</source>
        <translation>データム</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="30"/>
        <source>Scale</source>
        <translation>縮尺</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="30"/>
        <source>Rejected</source>
        <translation>棄却</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="42"/>
        <source>Double-click a run to open it in the results panel</source>
        <translation>計算をダブルクリックすると結果パネルで開きます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="55"/>
        <source>defined</source>
        <translation>あり</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="55"/>
        <source>arbitrary</source>
        <translation>任意（未定）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/run_list.py" line="65"/>
        <source>No scale bar or control point: lengths are in an arbitrary unit</source>
        <translation>スケールバーも基準点もありません：長さの単位は任意です</translation>
    </message>
</context>
<context>
    <name>ScaleBarDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="122"/>
        <source>New scale bar</source>
        <translation>新しいスケールバー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="134"/>
        <source>Scale bar from {} to {}</source>
        <translation>スケールバー {} – {}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="135"/>
        <source>Length:</source>
        <translation>長さ:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/photo_view.py" line="136"/>
        <source>Sigma of the length:</source>
        <translation>長さの標準偏差:</translation>
    </message>
</context>
<context>
    <name>SettingsDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="72"/>
        <source>RockPhoto settings</source>
        <translation>RockPhoto の設定</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="80"/>
        <source>Used for observations that carry no sigma of their own</source>
        <translation>個別の σ を持たない観測に使われます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="82"/>
        <source>Ring code, 12 sectors</source>
        <translation>リングコード（12 分割）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="83"/>
        <source>Ring code, 14 sectors</source>
        <translation>リングコード（14 分割）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="84"/>
        <source>MicMac (MMVII) 14-bit code</source>
        <translation>MicMac (MMVII) 14 ビットコード</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="85"/>
        <source>ArUco markers</source>
        <translation>ArUco マーカー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="86"/>
        <source>None (uncoded targets only)</source>
        <translation>なし（コードなしターゲットのみ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="96"/>
        <source>Bright targets on a dark ground (retro-reflective)</source>
        <translation>暗い背景に明るいターゲット（再帰反射）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="98"/>
        <source>Dark targets on a bright ground (printed)</source>
        <translation>明るい背景に暗いターゲット（印刷）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="116"/>
        <source>A-priori image sigma:</source>
        <translation>画像観測の事前 σ：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="118"/>
        <source>Coded targets:</source>
        <translation>コードターゲット：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="119"/>
        <source>Least target diameter:</source>
        <translation>ターゲットの最小直径：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="120"/>
        <source>Targets:</source>
        <translation>ターゲット：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="105"/>
        <source>c, xp, yp, k1, k2</source>
        <translation>c, xp, yp, k1, k2</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="106"/>
        <source>c, xp, yp only</source>
        <translation>c, xp, yp のみ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="107"/>
        <source>None: the camera table&apos;s values are held (calibrated camera)</source>
        <translation>なし: カメラ表の値に固定（キャリブレーション済みカメラ）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="112"/>
        <source>For monitoring, a camera calibrated once and held fixed (or the same few parameters in every epoch) keeps a weak calibration from showing up as displacement</source>
        <translation>計測では、一度キャリブレーションしたカメラを固定する（または各計測回で同じ少数の要素だけ推定する）と、弱いキャリブレーションが変位として現れるのを防げます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="117"/>
        <source>Camera parameters estimated:</source>
        <translation>推定する内部標定要素:</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="101"/>
        <source>Self-calibration (c, xp, yp, k1–k3, p1, p2; b1, b2 when significant)</source>
        <translation>セルフキャリブレーション（c、xp、yp、k1～k3、p1、p2。有意なら b1、b2）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/settings.py" line="103"/>
        <source>Extended lens model (also polynomial corrections the data show; high-precision work)</source>
        <translation>拡張レンズモデル（データが示す多項式補正も推定。高精度の作業向け）</translation>
    </message>
</context>
<context>
    <name>SiteDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="43"/>
        <source>Open site</source>
        <translation>現場を開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="43"/>
        <source>New site</source>
        <translation>新しい現場</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="43"/>
        <source>Copy site to</source>
        <translation>現場をコピー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="50"/>
        <source>GeoPackage file</source>
        <translation>GeoPackage ファイル</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="52"/>
        <source>PostgreSQL: {}</source>
        <translation>PostgreSQL：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="53"/>
        <source>Site in:</source>
        <translation>現場の場所：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="61"/>
        <source>Site GeoPackage (*.gpkg)</source>
        <translation>現場 GeoPackage (*.gpkg)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="65"/>
        <source>File:</source>
        <translation>ファイル：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="74"/>
        <source>Sites in this database:</source>
        <translation>このデータベースの現場：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="74"/>
        <source>Sites already there:</source>
        <translation>既にある現場：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="78"/>
        <source>letters, digits, _ or -, e.g. north_slope</source>
        <translation>英字・数字・_・-（例 north_slope）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="83"/>
        <source>The shared folder of the site&apos;s photos as this computer sees it; photo paths are kept relative to it</source>
        <translation>このコンピューターから見た現場の共有写真フォルダー。写真のパスはここからの相対パスで保存されます</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="87"/>
        <source>Site key:</source>
        <translation>現場キー：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="88"/>
        <source>Site name:</source>
        <translation>現場名：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="89"/>
        <source>Photo root:</source>
        <translation>写真ルート：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="101"/>
        <source>Open</source>
        <translation>開く</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="101"/>
        <source>Create</source>
        <translation>作成</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="101"/>
        <source>Copy</source>
        <translation>コピー</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="146"/>
        <source>This database holds no RockPhoto site yet: create one with New site… or Copy site to….</source>
        <translation>このデータベースにはまだ RockPhoto の現場がありません。新しい現場… か 現場をコピー… で作ってください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="189"/>
        <source>No such file: {}</source>
        <translation>ファイルがありません：{}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="191"/>
        <source>The file exists already; choose another name.</source>
        <translation>ファイルが既にあります。別の名前を選んでください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="197"/>
        <source>The site key takes letters, digits, _ and - (at most 40).</source>
        <translation>現場キーには英字・数字・_・- を使えます（40 文字まで）。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="201"/>
        <source>The database holds a site &apos;{}&apos; already; choose another key.</source>
        <translation>このデータベースには現場 '{}' が既にあります。別のキーを選んでください。</translation>
    </message>
</context>
<context>
    <name>SitePropertiesDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="226"/>
        <source>Site properties</source>
        <translation>現場のプロパティ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="231"/>
        <source>Site name:</source>
        <translation>現場名：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="236"/>
        <source>Database:</source>
        <translation>データベース：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="236"/>
        <source>File:</source>
        <translation>ファイル：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="237"/>
        <source>CRS:</source>
        <translation>座標系：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="237"/>
        <source>local (face view)</source>
        <translation>ローカル（正面図）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="238"/>
        <source>Access:</source>
        <translation>アクセス：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="238"/>
        <source>read-only: this database role may read the site but not change it</source>
        <translation>読み取り専用：このデータベースロールは現場を読めますが変更できません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="238"/>
        <source>read-only: the file cannot be written</source>
        <translation>読み取り専用：ファイルに書き込めません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="238"/>
        <source>read and write</source>
        <translation>読み書き可</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="246"/>
        <source>(none: photo paths are absolute)</source>
        <translation>（なし：写真のパスは絶対パス）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="250"/>
        <source>Photo root of the site:</source>
        <translation>現場の写真ルート：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="252"/>
        <source>Photo folder on this computer:</source>
        <translation>このコンピューターの写真フォルダー：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="253"/>
        <source>Where this computer sees the site&apos;s shared photo folder (another drive letter or mount point). Empty: the site&apos;s photo root. Kept in your QGIS settings, for this site only.</source>
        <translation>このコンピューターから見た現場の共有写真フォルダー（別のドライブ文字やマウント先）。空欄なら現場の写真ルートを使います。この現場についてだけ、あなたの QGIS の設定に保存されます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="260"/>
        <source>Photo folder:</source>
        <translation>写真フォルダー：</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/site_dialogs.py" line="260"/>
        <source>photo paths are relative to the site file&apos;s folder</source>
        <translation>写真のパスは現場ファイルのフォルダーからの相対パスです</translation>
    </message>
</context>
<context>
    <name>StrainDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="157"/>
        <source>Triangle {0} ({1}) — strain</source>
        <translation>三角形 {0}（{1}）— ひずみ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="165"/>
        <source>area strain ± 2σ</source>
        <translation>面積ひずみ ± 2σ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="173"/>
        <source>strain (10⁻⁶)</source>
        <translation>ひずみ (10⁻⁶)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="180"/>
        <source>Latest ({e}): area strain {a:.0f} × 10⁻⁶ (σ {s:.0f}), {sig}.</source>
        <translation>最新 ({e}): 面積ひずみ {a:.0f} × 10⁻⁶（σ {s:.0f}）、{sig}。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="180"/>
        <source>significant</source>
        <translation>有意</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="180"/>
        <source>not significant</source>
        <translation>有意でない</translation>
    </message>
</context>
<context>
    <name>TimeSeriesDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="49"/>
        <source>Target {} — displacement over time</source>
        <translation>ターゲット {} — 変位の経時変化</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="77"/>
        <source>|d| ± 2σ</source>
        <translation>|d| ± 2σ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="84"/>
        <source>east</source>
        <translation>東</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="84"/>
        <source>north</source>
        <translation>北</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="84"/>
        <source>up</source>
        <translation>上</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="96"/>
        <source>displacement (mm)</source>
        <translation>変位 (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="97"/>
        <source>{t}: from reference epoch {r}</source>
        <translation>{t}: 基準計測回 {r} からの変位</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="106"/>
        <source>Latest ({e}): |d| = {d:.2f} mm, σ = {s:.2f} mm, {sig}; management level {lvl}. Filled markers: significant.</source>
        <translation>最新 ({e}): |d| = {d:.2f} mm、σ = {s:.2f} mm、{sig}、管理レベル {lvl}。塗りつぶしの印は有意。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="106"/>
        <source>significant</source>
        <translation>有意</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="106"/>
        <source>not significant</source>
        <translation>有意でない</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="69"/>
        <source>MDD of the decision (all targets tested together)</source>
        <translation>判定の最小検出変位（MDD、全ターゲットをまとめて検定）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="74"/>
        <source>MDD of this target tested alone</source>
        <translation>このターゲット単独の最小検出変位（MDD）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="113"/>
        <source>MDD: the displacement the test detects with 80 % certainty in the least favourable direction; a smaller one can still be significant.</source>
        <translation>MDD：最も不利な方向でも検定が 80 % の確かさで検出する変位です。これより小さい変位でも有意になることがあります。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="124"/>
        <source>d MMM yyyy</source>
        <translation>yyyy年M月d日</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/time_series.py" line="129"/>
        <source>MMM yyyy</source>
        <translation>yyyy年M月</translation>
    </message>
</context>
<context>
    <name>TsCheckAlgorithm</name>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="464"/>
        <source>Check against total station</source>
        <translation>トータルステーションとの照合</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="467"/>
        <source>Deformation</source>
        <translation>変状解析</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="473"/>
        <source>Compares distances between target pairs from photogrammetry with the total station&apos;s (seed Table 5.2.2) and, with three or more common targets, fits a 3D similarity to the total-station frame.</source>
        <translation>写真測量によるターゲット間距離をトータルステーションの距離と比較し（表5.2.2）、共通ターゲットが3点以上あればトータルステーション座標系への3次元相似変換を求めます。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="473"/>
        <source>Writes distances.csv, tscheck.json and, with a similarity, residuals.csv into the output folder.</source>
        <translation>出力フォルダに distances.csv、tscheck.json と、相似変換を求めた場合は residuals.csv を書き出します。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="488"/>
        <source>Adjusted points (points.csv)</source>
        <translation>調整済みの点 (points.csv)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="493"/>
        <source>Target pairs (CSV)</source>
        <translation>ターゲットのペア (CSV)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="501"/>
        <source>Total-station sigma, constant part (mm)</source>
        <translation>トータルステーションの標準偏差・固定分 (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="504"/>
        <source>Total-station sigma, distance part (ppm)</source>
        <translation>トータルステーションの標準偏差・距離比例分 (ppm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="507"/>
        <source>Outlier factor</source>
        <translation>異常値の判定係数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="510"/>
        <source>Output folder</source>
        <translation>出力フォルダ</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="513"/>
        <source>Pairs compared</source>
        <translation>比較したペア数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="514"/>
        <source>Distance RMS (mm)</source>
        <translation>距離の RMS (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="515"/>
        <source>Outliers</source>
        <translation>異常値の数</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="516"/>
        <source>Similarity RMS (mm)</source>
        <translation>相似変換の RMS (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="528"/>
        <source>Give the total-station coordinates, the target pairs with measured distances, or both</source>
        <translation>トータルステーション座標、実測距離付きのターゲットペア、またはその両方を指定してください</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="533"/>
        <source>No output folder given</source>
        <translation>出力フォルダが指定されていません</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="542"/>
        <source>Comparing with the total station</source>
        <translation>トータルステーションと比較中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="473"/>
        <source>Points: points.csv of an adjust output (points_cov.csv beside it is used). Total-station file: CSV (target,E,N,H, target,N,E,H or target,X,Y,H; H or Z; UTF-8 or Shift_JIS) or SIMA (.sim); X,Y columns follow the CRS&apos;s axis order (JGD2011: X north, Y east; without a CRS X east). Pairs: a,b[,distance_m]. Give the total-station file, the pairs, or both.</source>
        <translation>点：調整計算出力の points.csv（同じフォルダの points_cov.csv も使います）。トータルステーションファイル：CSV（target,E,N,H、target,N,E,H または target,X,Y,H。H または Z。UTF-8 または Shift_JIS）または SIMA（.sim）。X,Y の列は座標系の軸の順序に従います（JGD2011：X が北、Y が東。座標系の指定がなければ X が東）。ペア：a,b[,distance_m]。トータルステーションファイル、ペア、またはその両方を指定してください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="490"/>
        <source>Total-station coordinates (CSV or SIMA)</source>
        <translation>トータルステーション座標（CSV または SIMA）</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="490"/>
        <source>Total-station points (*.csv *.txt *.sim *.SIM)</source>
        <translation>トータルステーション点 (*.csv *.txt *.sim *.SIM)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="495"/>
        <source>CRS of the total-station coordinates</source>
        <translation>トータルステーション座標の座標系</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="497"/>
        <source>X,Y columns of the total-station file</source>
        <translation>トータルステーションファイルの X,Y の列</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="497"/>
        <source>by the CRS&apos;s axis order</source>
        <translation>座標系の軸の順序に従う</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="497"/>
        <source>X north, Y east</source>
        <translation>X が北、Y が東</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/processing/deformation_algorithms.py" line="497"/>
        <source>X east, Y north</source>
        <translation>X が東、Y が北</translation>
    </message>
</context>
<context>
    <name>TsCheckDialog</name>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="17"/>
        <source>Total-station check</source>
        <translation>トータルステーション検証</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="21"/>
        <source>{n} check point(s); RMS of the 3D difference {rms} mm; {k} outlier(s){names}</source>
        <translation>検証点 {n} 点、3次元較差の RMS {rms} mm、外れ値 {k} 点{names}</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="27"/>
        <source>Point</source>
        <translation>点名</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="27"/>
        <source>ΔE (mm)</source>
        <translation>ΔE (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="27"/>
        <source>ΔN (mm)</source>
        <translation>ΔN (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="27"/>
        <source>ΔH (mm)</source>
        <translation>ΔH (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="28"/>
        <source>3D (mm)</source>
        <translation>3次元 (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="28"/>
        <source>σ (mm)</source>
        <translation>σ (mm)</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="28"/>
        <source>Outlier</source>
        <translation>外れ値</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="37"/>
        <source>yes</source>
        <translation>はい</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="48"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/ts_check_view.py" line="55"/>
        <source>Differences total station − photogrammetry after the georeferencing (east, north, height); an outlier differs by more than 3 σ.</source>
        <translation>座標変換後のトータルステーション − 写真測量の較差（東・北・高さ）。外れ値は 3σ を超える較差です。</translation>
    </message>
</context>
<context>
    <name>dock</name>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="138"/>
        <source>The report needs an adjusted epoch: adjust one first.</source>
        <translation>報告書には調整計算済みの計測回が必要です：先に調整計算を行ってください。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="156"/>
        <source>Writing the report</source>
        <translation>報告書を作成中</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="169"/>
        <source>Report opened as the layout &apos;{0}&apos;.</source>
        <translation>報告書をレイアウト '{0}' として開きました。</translation>
    </message>
    <message>
        <location filename="../rockphoto_plugin/gui/report_dialog.py" line="176"/>
        <source>Report written: {0} ({1} pages).</source>
        <translation>報告書を書き出しました：{0}（{1} ページ）。</translation>
    </message>
</context>
</TS>
